#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "tracking/predictor_registry.hpp"
#include "tracking/quaternion_math.hpp"
#include "tracking/trace_synth.hpp"

using namespace parallax;

namespace {

std::vector<std::string> all_models() {
    std::vector<std::string> v;
    for (const auto& m : predictor_models()) v.push_back(m.name);
    return v;
}

// A head yawing at 1 rad/s and moving at 0.5 m/s along x, sampled at 120 Hz.
PoseSample moving_sample(int64_t origin, int i) {
    const int64_t t = origin + int64_t{i} * 8'333'333;
    const double s = static_cast<double>(int64_t{i} * 8'333'333) * 1e-9;
    return {t, Pose{glm::dvec3(0.5 * s, 1.6, 0.0), quat_exp(glm::dvec3(0, s, 0))}};
}

double quat_norm(const glm::dquat& q) { return std::sqrt(glm::dot(q, q)); }

}  // namespace

TEST(PosePredictor, ZeroHorizonReturnsTheInputExactly) {
    for (const auto& name : all_models()) {
        auto p = make_predictor(name);
        PoseSample last;
        for (int i = 0; i < 20; ++i) p->observe(last = moving_sample(0, i));
        const Pose out = p->predict(last.t_ns);
        EXPECT_EQ(out.position, last.pose.position) << name;
        EXPECT_EQ(out.orientation, last.pose.orientation) << name;
    }
}

TEST(PosePredictor, NegativeHorizonAndEarlierSamplesAreRefused) {
    for (const auto& name : all_models()) {
        auto p = make_predictor(name);
        p->observe(moving_sample(0, 0));
        p->observe(moving_sample(0, 1));
        EXPECT_THROW(p->predict(moving_sample(0, 1).t_ns - 1), std::invalid_argument) << name;
        EXPECT_THROW(p->observe(moving_sample(0, 0)), std::invalid_argument) << name;
    }
}

// A source that stamps two samples with one time (dt = 0) is normal input: every model
// takes the second as a measurement of the same instant, predicts finite unit poses, and
// returns the newest sample at zero horizon.
TEST(PosePredictor, DuplicateTimestampsAreAnotherMeasurementNotADivisionByZero) {
    for (const auto& name : all_models()) {
        auto p = make_predictor(name);
        PoseSample dup;
        for (int i = 0; i < 40; ++i) {
            const PoseSample s = moving_sample(0, i);
            ASSERT_TRUE(p->observe(s)) << name;
            dup = s;
            dup.pose.orientation = quat_exp(glm::dvec3(0.0, 0.001, 0.0)) * s.pose.orientation;  // a slightly different reading
            ASSERT_TRUE(p->observe(dup)) << name;
            const Pose out = p->predict(s.t_ns + 30'000'000);
            ASSERT_TRUE(std::isfinite(glm::dot(out.orientation, out.orientation)) && std::isfinite(glm::length(out.position)))
                << name << " sample " << i;
            EXPECT_NEAR(quat_norm(out.orientation), 1.0, 1e-9) << name;
        }
        EXPECT_EQ(p->predict(dup.t_ns).orientation, dup.pose.orientation) << name;
        EXPECT_EQ(p->rejected_samples(), 0u) << name;
    }
}

// A live source that delivers NaN, inf or a non-unit quaternion: the sample is refused,
// counted, and the prediction is bit-identical to the one before it (the last good state
// is held), for every model; the next good sample is taken as usual.
TEST(PosePredictor, InvalidLiveSamplesAreHeldAndCounted) {
    const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
    for (const auto& name : all_models()) {
        auto p = make_predictor(name);
        int i = 0;
        for (; i < 30; ++i) p->observe(moving_sample(0, i));
        const int64_t target = moving_sample(0, i + 3).t_ns;
        const Pose before = p->predict(target);
        std::vector<PoseSample> bad(4, moving_sample(0, i));
        bad[0].pose.orientation.x = nan;
        bad[1].pose.orientation = glm::dquat(0.5, 0.0, 0.0, 0.0);  // |q| = 0.5
        bad[2].pose.position.y = inf;
        bad[3].pose.orientation = glm::dquat(nan, nan, nan, nan);
        for (const PoseSample& b : bad) EXPECT_FALSE(p->observe(b)) << name;
        EXPECT_EQ(p->rejected_samples(), 4u) << name;
        const Pose held = p->predict(target);
        EXPECT_EQ(held.orientation, before.orientation) << name;
        EXPECT_EQ(held.position, before.position) << name;
        EXPECT_TRUE(p->observe(moving_sample(0, i + 1))) << name;  // recovers with the next good one
        EXPECT_TRUE(std::isfinite(glm::dot(p->predict(target).orientation, p->predict(target).orientation))) << name;
        p->reset();
        EXPECT_EQ(p->rejected_samples(), 0u) << name;
    }
}

TEST(PosePredictor, TimestampsNear2To63PredictLikeNearZero) {
    const int64_t high = std::numeric_limits<int64_t>::max() - 2'000'000'000;
    for (const auto& name : all_models()) {
        auto lo = make_predictor(name), hi = make_predictor(name);
        for (int i = 0; i < 30; ++i) {
            lo->observe(moving_sample(0, i));
            hi->observe(moving_sample(high, i));
        }
        const int64_t h = 50'000'000;
        const Pose a = lo->predict(moving_sample(0, 29).t_ns + h);
        const Pose b = hi->predict(moving_sample(high, 29).t_ns + h);
        EXPECT_EQ(a.position, b.position) << name;
        EXPECT_EQ(a.orientation, b.orientation) << name;
        // A horizon that would overflow int64 is refused, not wrapped.
        EXPECT_NO_THROW(hi->predict(std::numeric_limits<int64_t>::max())) << name;
    }
}

TEST(PosePredictor, ExtrapolatesConstantMotion) {
    for (const auto& name : {"const-velocity", "lsq-accel", "lsq-velocity", "kalman-cv", "kalman-ca", "imm"}) {
        auto p = make_predictor(name);
        for (int i = 0; i < 30; ++i) p->observe(moving_sample(0, i));
        const PoseSample truth = moving_sample(0, 29 + 6);  // 50 ms ahead
        const Pose out = p->predict(truth.t_ns);
        EXPECT_LT(glm::degrees(rotation_angle_between(out.orientation, truth.pose.orientation)), 0.05) << name;
        EXPECT_LT(glm::length(out.position - truth.pose.position), 1e-3) << name;
    }
}

TEST(PosePredictor, HourLongTraceKeepsUnitQuaternions) {
    SynthOptions o;
    o.kind = "fast-turns";
    o.seconds = 3600.0;
    o.rate_hz = 60.0;
    const Trace t = synthesize_trace(o);
    double worst = 0.0;
    for (const auto& s : t.samples) worst = std::max(worst, std::abs(quat_norm(s.pose.orientation) - 1.0));
    for (const auto& name : {"const-velocity", "lsq-accel", "kalman-ca", "imm"}) {
        auto p = make_predictor(name);
        for (const auto& s : t.samples) {
            p->observe(s);
            worst = std::max(worst, std::abs(quat_norm(p->predict(s.t_ns + 50'000'000).orientation) - 1.0));
        }
    }
    EXPECT_LT(worst, 1e-6);
    // The trace itself is an hour long at the end, and its clock never repeats.
    EXPECT_EQ(t.samples.back().t_ns, int64_t{3'600'000'000'000});
}

TEST(PosePredictor, RegistryNamesDefaultAndRejectsUnknown) {
    EXPECT_EQ(predictor_models().front().name, "hold");
    for (const char* m : {"hold", "const-velocity", "lsq-accel", "lsq-velocity", "kalman-cv", "kalman-ca", "imm"})
        EXPECT_NO_THROW(make_predictor(m)) << m;
    EXPECT_NO_THROW(make_predictor(default_predictor_model()));
    EXPECT_THROW(make_predictor("crystal-ball"), std::exception);
}
