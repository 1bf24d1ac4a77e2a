#include "tracking/orientation_fusion.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtx/quaternion.hpp>

#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

const glm::dvec3 kUp(0.0, 1.0, 0.0);

}  // namespace

void OrientationFusion::level_from_accel(const glm::dvec3& accel) {
    // At start the accelerometer is the only absolute reference: tilt from gravity,
    // yaw arbitrarily 0 (unobservable).
    const double n = glm::length(accel);
    if (n < 1e-6) return;
    q_ = renormalized(glm::rotation(accel / n, kUp));
    initialized_ = true;
}

void OrientationFusion::track_rest(const glm::dvec3& gyro, const glm::dvec3& accel, double dt_s) {
    const bool quiet = std::abs(glm::length(accel) - config_.gravity) < config_.accel_tolerance &&
                       glm::length(gyro - bias_) < config_.rest_rate;
    rest_time_s_ = quiet ? rest_time_s_ + dt_s : 0.0;
}

void OrientationFusion::update(const glm::dvec3& gyro, const glm::dvec3& accel, double dt_s) {
    if (!initialized_) {
        level_from_accel(accel);
        return;
    }
    if (!(dt_s > 0.0)) return;
    track_rest(gyro, accel, dt_s);
    glm::dvec3 rate = gyro - bias_;
    if (at_rest()) {
        const glm::dvec3 measured_up = glm::normalize(accel);
        const glm::dvec3 predicted_up = glm::conjugate(q_) * kUp;
        rate += config_.tilt_gain * glm::cross(measured_up, predicted_up);
        if (glm::length(gyro - bias_) < config_.bias_rate) {
            const double alpha = std::min(1.0, dt_s / config_.bias_time_constant_s);
            bias_ = glm::clamp(bias_ + alpha * (gyro - bias_), -config_.max_bias, config_.max_bias);
        }
    }
    last_rate_ = gyro - bias_;
    q_ = renormalized(q_ * quat_exp(rate * dt_s));
}

glm::dvec3 OrientationFusion::angular_velocity_world() const { return q_ * last_rate_; }

void OrientationFusion::reset() {
    q_ = glm::dquat(1.0, 0.0, 0.0, 0.0);
    bias_ = glm::dvec3(0.0);
    last_rate_ = glm::dvec3(0.0);
    rest_time_s_ = 0.0;
    initialized_ = false;
}

}  // namespace parallax
