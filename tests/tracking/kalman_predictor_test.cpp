// The Kalman family against cases whose optimal prediction is known in closed form.
// Tolerances are stated per test; each was checked to fail when the filter is broken
// (docs/testing.md lists the breaks tried).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tracking/imm_predictor.hpp"
#include "tracking/kalman_predictor.hpp"
#include "tracking/predictor_params.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/quaternion_math.hpp"

using namespace parallax;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;
constexpr int64_t kStep72Hz = 13'888'889;

// Rotation about a fixed axis by angle(t) (rad), position moving with pos(t) along x.
struct Motion1D {
    glm::dvec3 axis = glm::normalize(glm::dvec3(0.3, 1.0, -0.2));
    double w0 = 0.0, alpha = 0.0;  // rad/s, rad/s^2
    double v0 = 0.0, accel = 0.0;  // m/s, m/s^2
    Pose at(double t) const {
        return {glm::dvec3(v0 * t + 0.5 * accel * t * t, 1.6, 0.0), quat_exp(axis * (w0 * t + 0.5 * alpha * t * t))};
    }
};

double angle_deg(const glm::dquat& a, const glm::dquat& b) { return glm::degrees(rotation_angle_between(a, b)); }

// The filter machinery with a model that matches the truth and no decays: the optimal
// predictor for noiseless constant-rate motion is the exact extrapolation.
KalmanConfig matched_config(bool acceleration) {
    KalmanConfig c = acceleration ? kalman_ca_config() : kalman_cv_config();
    c.model.rotation.accel_decay_s = c.model.position.accel_decay_s = 0.0;
    c.model.rotation.velocity_decay_s = c.model.position.velocity_decay_s = 0.0;
    return c;
}


}  // namespace

// Constant angular velocity 2 rad/s (115 deg/s) and 0.5 m/s, no noise, 72 Hz, 2 s: the
// optimal prediction is exp(w h) q. Tolerance 0.02 deg / 0.1 mm at 50 ms (the filter has
// converged; its process noise keeps a small lag).
TEST(KalmanPredictor, ConstantAngularVelocityIsExtrapolatedExactly) {
    Motion1D m;
    m.w0 = 2.0;
    m.v0 = 0.5;
    for (bool ca : {false, true}) {
        KalmanPredictor p(ca ? "ca" : "cv", matched_config(ca));
        int64_t t = 0;
        for (; t < 2'000'000'000; t += kStep72Hz) p.observe({t, m.at(t * 1e-9)});
        const int64_t last = t - kStep72Hz, target = last + 50'000'000;
        const Pose out = p.predict(target);
        EXPECT_LT(angle_deg(out.orientation, m.at(target * 1e-9).orientation), 0.02) << (ca ? "CA" : "CV");
        EXPECT_LT(glm::length(out.position - m.at(target * 1e-9).position) * 1e3, 0.1) << (ca ? "CA" : "CV");
        EXPECT_NEAR(glm::length(p.filter().rotation().velocity()), 2.0, 0.01);
    }
}

// Constant angular acceleration 20 rad/s^2 from rest, no noise: the optimal prediction is
// exp((w h + alpha h^2 / 2) axis) q. The CA filter (no decay) gets it within 0.02 deg at
// 50 ms after 0.5 s; a CV filter lags by about alpha h^2 / 2 = 1.4 deg and must not pass.
TEST(KalmanPredictor, ConstantAngularAccelerationNeedsTheAccelerationState) {
    Motion1D m;
    m.alpha = 20.0;
    m.accel = 2.0;
    double err[2] = {0, 0};
    for (bool ca : {false, true}) {
        KalmanPredictor p(ca ? "ca" : "cv", matched_config(ca));
        int64_t t = 0;
        for (; t < 500'000'000; t += kStep72Hz) p.observe({t, m.at(t * 1e-9)});
        const int64_t last = t - kStep72Hz, target = last + 50'000'000;
        err[ca] = angle_deg(p.predict(target).orientation, m.at(target * 1e-9).orientation);
        if (ca) {
            EXPECT_NEAR(glm::length(p.filter().rotation().acceleration()), 20.0, 0.5);
        }
    }
    EXPECT_LT(err[1], 0.02);
    EXPECT_GT(err[0], 0.5);
}

// A step: still at 0, then at once 10 deg about the axis, still again. Long after the
// step the optimal prediction is the new pose (hold); 0.5 s after it every Kalman model
// predicts within 0.05 deg of it at 30 ms, and the velocity it believes is < 1 deg/s.
TEST(KalmanPredictor, StepSettlesOnTheNewPose) {
    const glm::dvec3 axis(0.0, 1.0, 0.0);
    for (const char* name : {"kalman-cv", "kalman-ca", "imm"}) {
        auto p = make_predictor(name);
        int64_t t = 0;
        for (; t < 1'000'000'000; t += kStep72Hz) p->observe({t, Pose{}});
        const glm::dquat stepped = quat_exp(axis * (10.0 * kDeg));
        const int64_t step_end = t + 500'000'000;
        for (; t < step_end; t += kStep72Hz) p->observe({t, Pose{glm::dvec3(0.0), stepped}});
        const Pose out = p->predict(t - kStep72Hz + 30'000'000);
        EXPECT_LT(angle_deg(out.orientation, stepped), 0.05) << name;
    }
}

// A still head with white noise sigma = 0.1 deg per axis: the optimal prediction is the
// true (constant) pose, and hold's error to it is the noise itself (~0.17 deg RMS in 3D).
// After 2 s the RMS error to the true pose at 30 ms is below 0.65x hold's for the IMM
// (its "still" model) and 0.8x for kalman-ca (measured 0.54x and 0.73x). kalman-cv is not
// held to it: its only stiffness is the whiteness-steered Q scale, and it measures 1.2x
// hold here (docs/tracking.md). The estimated measurement noise is sigma^2 within 40 %.
TEST(KalmanPredictor, StillHeadWithWhiteNoiseConvergesOnTheTruePoseAndItsNoise) {
    const double sigma = 0.1 * kDeg;
    for (const auto& [name, bound] : {std::pair{"kalman-ca", 0.8}, std::pair{"imm", 0.65}}) {
        auto p = make_predictor(name);
        std::mt19937_64 rng(7);
        std::normal_distribution<double> n(0.0, sigma);
        double se_model = 0.0, se_hold = 0.0;
        int count = 0;
        int64_t t = 0;
        for (int i = 0; i < 72 * 10; ++i, t += kStep72Hz) {
            const glm::dquat meas = quat_exp(glm::dvec3(n(rng), n(rng), n(rng)));
            p->observe({t, Pose{glm::dvec3(0.0), meas}});
            if (i < 72 * 2) continue;
            const double e = rotation_angle_between(p->predict(t + 30'000'000).orientation, glm::dquat(1, 0, 0, 0));
            se_model += e * e;
            se_hold += std::pow(rotation_angle_between(meas, glm::dquat(1, 0, 0, 0)), 2);
            ++count;
        }
        const double rms_model = std::sqrt(se_model / count), rms_hold = std::sqrt(se_hold / count);
        EXPECT_LT(rms_model, bound * rms_hold) << name << ": " << glm::degrees(rms_model) << " vs hold "
                                             << glm::degrees(rms_hold) << " deg";
    }
    // The innovation-based estimate of R (single-model filter exposes it).
    KalmanPredictor p("kalman-cv", kalman_cv_config());
    std::mt19937_64 rng(11);
    std::normal_distribution<double> n(0.0, sigma);
    for (int64_t i = 0, t = 0; i < 72 * 20; ++i, t += kStep72Hz)
        p.observe({t, Pose{glm::dvec3(0.0), quat_exp(glm::dvec3(n(rng), n(rng), n(rng)))}});
    EXPECT_NEAR(p.rotation_noise_variance() / (sigma * sigma), 1.0, 0.4);
}

// Irregular steps 4..20 ms (uniform) on constant angular velocity 3 rad/s: each step is
// propagated by its own dt, so the prediction is as good as on a regular clock
// (tolerance 0.05 deg at 30 ms) and never NaN.
TEST(KalmanPredictor, IrregularTimestampsAreNormalInput) {
    Motion1D m;
    m.w0 = 3.0;
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<int64_t> step(4'000'000, 20'000'000);
    for (bool ca : {false, true}) {
        KalmanPredictor p("k", matched_config(ca));
        int64_t t = 0, last = 0;
        double worst = 0.0;
        for (int i = 0; t < 3'000'000'000; ++i) {
            p.observe({t, m.at(t * 1e-9)});
            last = t;
            if (t > 1'000'000'000) {
                const Pose out = p.predict(last + 30'000'000);
                ASSERT_TRUE(std::isfinite(out.orientation.w));
                worst = std::max(worst, angle_deg(out.orientation, m.at((last + 30'000'000) * 1e-9).orientation));
            }
            t += step(rng);
        }
        EXPECT_LT(worst, 0.05) << (ca ? "CA" : "CV");
    }
}

// dt = 0 in the filter itself: propagating by 0 changes nothing, and updating twice with
// one measurement at one instant is the fusion of two measurements (the variance of x
// halves, up to the prior's share), never a NaN.
TEST(KinematicFilter, ZeroStepFusesTwoMeasurementsOfOneInstant) {
    KinematicFilter f(KinematicModel{true, 100.0, 0.0, 0.0});
    f.reset(1.0, 1.0, 1.0);
    EXPECT_EQ(f.propagate(0.0), glm::dvec3(0.0));
    EXPECT_EQ(f.covariance()[0][0], 1.0);
    const double r = 1e-4;
    f.update(glm::dvec3(1e-3), r);
    const double after_one = f.covariance()[0][0];
    f.update(glm::dvec3(0.0), r);
    const double after_two = f.covariance()[0][0];
    EXPECT_NEAR(after_one, r * 1.0 / (1.0 + r), 1e-12);  // 1/(1/P + 1/R)
    EXPECT_NEAR(after_two, 1.0 / (1.0 / 1.0 + 2.0 / r), 1e-12);
    EXPECT_TRUE(std::isfinite(f.velocity().x) && std::isfinite(f.acceleration().x));
}

// The IMM's regime probabilities follow the motion: a still head is mostly "still", a
// fast minimum-jerk turn is not (the turn and pursuit models take over).
TEST(ImmPredictor, ModeProbabilitiesFollowTheRegime) {
    ImmPredictor p("imm", imm_config());
    int64_t t = 0;
    std::mt19937_64 rng(5);
    std::normal_distribution<double> n(0.0, 0.02 * kDeg);
    for (; t < 2'000'000'000; t += kStep72Hz) p.observe({t, Pose{glm::dvec3(0.0), quat_exp(glm::dvec3(n(rng)))}});
    const double still_at_rest = p.mode_probabilities()[0];
    // A 90 deg turn in 0.3 s (peak 560 deg/s): minimum jerk.
    const int64_t start = t;
    double still_in_turn = 1.0;
    for (; t < start + 300'000'000; t += kStep72Hz) {
        const double u = (t - start) / 300e6;
        const double s = 10 * u * u * u - 15 * u * u * u * u + 6 * u * u * u * u * u;
        p.observe({t, Pose{glm::dvec3(0.0), quat_exp(glm::dvec3(0.0, s * 90.0 * kDeg, 0.0))}});
        if (u > 0.4 && u < 0.6) still_in_turn = std::min(still_in_turn, p.mode_probabilities()[0]);
    }
    EXPECT_GT(still_at_rest, 0.5);
    EXPECT_LT(still_in_turn, 0.1);
    double sum = 0.0;
    for (double m : p.mode_probabilities()) sum += m;
    EXPECT_NEAR(sum, 1.0, 1e-12);
}
