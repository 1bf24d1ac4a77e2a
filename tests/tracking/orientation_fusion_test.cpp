#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "tracking/orientation_fusion.hpp"
#include "tracking/quaternion_math.hpp"

using namespace parallax;

namespace {

constexpr double kG = 9.80665;
const glm::dvec3 kUp(0, 1, 0);

glm::dvec3 gravity_in_body(const glm::dquat& q) { return glm::conjugate(q) * (kG * kUp); }

double tilt_error_deg(const glm::dquat& estimate, const glm::dquat& truth) {
    const glm::dvec3 a = estimate * (glm::conjugate(truth) * kUp);  // truth's up seen through the estimate
    return glm::degrees(std::acos(std::clamp(glm::dot(a, kUp), -1.0, 1.0)));
}

// Yaw of q: heading of the head's forward (-Z) projected on the ground plane.
double yaw_deg(const glm::dquat& q) {
    const glm::dvec3 f = q * glm::dvec3(0, 0, -1);
    return glm::degrees(std::atan2(-f.x, -f.z));
}

}  // namespace

TEST(OrientationFusion, ConvergesToGravityFromWrongTilt) {
    OrientationFusion f;
    const glm::dquat truth = glm::angleAxis(glm::radians(10.0), glm::dvec3(0, 0, 1));
    f.set_orientation(glm::angleAxis(glm::radians(30.0), glm::dvec3(1, 0, 0)));  // 30 deg off
    for (int i = 0; i < 4000; ++i) f.update(glm::dvec3(0.0), gravity_in_body(truth), 1e-3);  // 4 s still
    EXPECT_LT(tilt_error_deg(f.orientation(), truth), 0.1);
    EXPECT_TRUE(f.at_rest());
}

TEST(OrientationFusion, LearnsGyroBiasAtRestAndMeasuresYawDrift) {
    // A 0.5 deg/s bias on every axis plus white noise (sigma 0.2 deg/s per 1 kHz sample,
    // typical of a DK2-class MEMS gyro).
    const glm::dvec3 bias(glm::radians(0.5));
    std::mt19937_64 rng(3);
    std::normal_distribution<double> noise(0.0, glm::radians(0.2));
    auto run_still = [&](OrientationFusion& f, double seconds) {
        for (int i = 0; i < static_cast<int>(seconds * 1000); ++i)
            f.update(bias + glm::dvec3(noise(rng), noise(rng), noise(rng)), gravity_in_body(glm::dquat(1, 0, 0, 0)),
                     1e-3);
    };
    OrientationFusion fused;
    FusionConfig no_bias_cfg;
    no_bias_cfg.bias_time_constant_s = 1e12;  // bias learning off: the uncorrected gyro
    OrientationFusion raw(no_bias_cfg);
    run_still(fused, 10.0);  // learning period
    run_still(raw, 10.0);
    EXPECT_NEAR(fused.gyro_bias().y, bias.y, glm::radians(0.05));
    const double yaw0 = yaw_deg(fused.orientation()), raw0 = yaw_deg(raw.orientation());
    run_still(fused, 60.0);
    run_still(raw, 60.0);
    const double drift = std::abs(yaw_deg(fused.orientation()) - yaw0);
    const double raw_drift = std::abs(yaw_deg(raw.orientation()) - raw0);
    std::printf("yaw drift over 60 s still: %.3f deg with bias estimation, %.2f deg without\n", drift, raw_drift);
    EXPECT_LT(drift, 1.0);
    EXPECT_GT(raw_drift, 25.0);  // 0.5 deg/s * 60 s = 30 deg
    EXPECT_LT(tilt_error_deg(fused.orientation(), glm::dquat(1, 0, 0, 0)), 0.2);
}

TEST(OrientationFusion, NoGravityCorrectionWhileMoving) {
    OrientationFusion f;
    f.update(glm::dvec3(0.0), gravity_in_body(glm::dquat(1, 0, 0, 0)), 0.0);  // level start
    // Spinning at 3 rad/s with a misleading accelerometer: the tilt must follow the gyro only.
    glm::dquat truth(1, 0, 0, 0);
    for (int i = 0; i < 500; ++i) {
        truth = renormalized(truth * quat_exp(glm::dvec3(0, 3.0, 0) * 1e-3));
        f.update(glm::dvec3(0, 3.0, 0), glm::dvec3(3.0, 9.0, 0.0), 1e-3);
    }
    EXPECT_LT(glm::degrees(rotation_angle_between(f.orientation(), truth)), 0.01);
}
