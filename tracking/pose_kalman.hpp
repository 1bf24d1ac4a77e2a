#pragma once
// One motion model's error-state Kalman filter for a whole pose: orientation on SO(3)
// (nominal unit quaternion, world-frame rotation-vector error, q = exp(dtheta) q_nominal)
// and position (nominal p, error dp), each a KinematicFilter over its three axes.
//
//   propagate(dt):  q <- exp(dtheta_model(dt)) q,  p <- p + dp_model(dt)
//   update(z):      d = log(q_meas q^-1) (world-frame innovation), correction K d,
//                   q <- exp(K_x d) q; position likewise with d = p_meas - p
//
// The angular rates are world-frame, as everywhere in prediction (Motion in
// pose_predictor.hpp). The cross-axis term w x dtheta of the error dynamics is left out:
// over one 8-16 ms step at 200 deg/s it is a 2-3 % coupling that the next update absorbs,
// and without it the three axes share one covariance (kinematic_filter.hpp).
#include "tracking/kinematic_filter.hpp"
#include "tracking/pose.hpp"

namespace parallax {

struct PoseKalmanModel {
    KinematicModel rotation;  // rad
    KinematicModel position;  // m
};

// What one measurement update saw, for noise adaptation and model likelihoods.
struct ChannelInnovation {
    glm::dvec3 innovation{0.0};  // measured - nominal before the update
    double variance = 0.0;       // its predicted variance per axis (S)
};
struct PoseInnovation {
    ChannelInnovation rotation, position;
};

class PoseKalman {
public:
    explicit PoseKalman(const PoseKalmanModel& model = {});

    // Starts at `measured` with measurement variances r_rot (rad^2) and r_pos (m^2), at rest
    // with the prior uncertainty on the rates of a head (kinematic_filter.cpp).
    void start(const Pose& measured, double r_rot, double r_pos);
    void propagate(double dt, double rot_q_scale = 1.0, double pos_q_scale = 1.0);
    PoseInnovation update(const Pose& measured, double r_rot, double r_pos);
    // `anchor` moved on by the current rates for h >= 0 seconds.
    Pose extrapolate(const Pose& anchor, double h) const;

    const Pose& nominal() const { return nominal_; }
    void set_nominal(const Pose& pose) { nominal_ = pose; }
    KinematicFilter& rotation() { return rotation_; }
    KinematicFilter& position() { return position_; }
    const KinematicFilter& rotation() const { return rotation_; }
    const KinematicFilter& position() const { return position_; }

private:
    KinematicFilter rotation_, position_;
    Pose nominal_;
};

}  // namespace parallax

namespace parallax {

// Where predictions start: the filtered pose (t = 0), the last sample itself (t = 1) or
// between. On a trace whose noise is correlated over many samples (a headset's own
// fused tracking) the sample is the better start; on white noise the filtered pose.
Pose blend_poses(const Pose& filtered, const Pose& sample, double t);

}  // namespace parallax
