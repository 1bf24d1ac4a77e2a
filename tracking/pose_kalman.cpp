#include "tracking/pose_kalman.hpp"

#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

// Prior spread of a head's rates before any data: 2 rad/s (115 deg/s) and 50 rad/s^2
// turning, 1 m/s and 10 m/s^2 moving (LaValle et al. 2014 report peaks of a few hundred
// deg/s and about 10^3 deg/s^2). Only the first few samples see these.
constexpr double kAngularRateVar = 2.0 * 2.0, kAngularAccelVar = 50.0 * 50.0;
constexpr double kLinearRateVar = 1.0, kLinearAccelVar = 10.0 * 10.0;

ChannelInnovation correct(KinematicFilter& f, const glm::dvec3& z, double r, glm::dvec3& correction) {
    ChannelInnovation c;
    c.innovation = z;
    c.variance = f.innovation_variance(r);
    correction = f.update(z, r);
    return c;
}

}  // namespace

PoseKalman::PoseKalman(const PoseKalmanModel& model) : rotation_(model.rotation), position_(model.position) {}

void PoseKalman::start(const Pose& measured, double r_rot, double r_pos) {
    nominal_ = measured;
    rotation_.reset(r_rot, kAngularRateVar, kAngularAccelVar);
    position_.reset(r_pos, kLinearRateVar, kLinearAccelVar);
}

void PoseKalman::propagate(double dt, double rot_q_scale, double pos_q_scale) {
    nominal_.orientation = renormalized(quat_exp(rotation_.propagate(dt, rot_q_scale)) * nominal_.orientation);
    nominal_.position += position_.propagate(dt, pos_q_scale);
}

PoseInnovation PoseKalman::update(const Pose& measured, double r_rot, double r_pos) {
    PoseInnovation out;
    glm::dvec3 c(0.0);
    const glm::dquat meas = same_hemisphere(measured.orientation, nominal_.orientation);
    out.rotation = correct(rotation_, quat_log(meas * glm::conjugate(nominal_.orientation)), r_rot, c);
    nominal_.orientation = renormalized(quat_exp(c) * nominal_.orientation);
    out.position = correct(position_, measured.position - nominal_.position, r_pos, c);
    nominal_.position += c;
    return out;
}

Pose PoseKalman::extrapolate(const Pose& anchor, double h) const {
    Pose out;
    out.position = anchor.position + position_.displacement(h);
    out.orientation = renormalized(quat_exp(rotation_.displacement(h)) * anchor.orientation);
    return out;
}

}  // namespace parallax

namespace parallax {

Pose blend_poses(const Pose& filtered, const Pose& sample, double t) {
    if (t >= 1.0) return sample;
    Pose out;
    out.position = filtered.position + t * (sample.position - filtered.position);
    out.orientation = slerp_shortest(filtered.orientation, sample.orientation, t);
    return out;
}

}  // namespace parallax
