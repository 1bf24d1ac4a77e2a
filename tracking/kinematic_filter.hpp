#pragma once
// A Kalman filter for one kinematic chain x -> v -> a, applied to all three axes of a
// vector at once. Every axis gets the same model and the same scalar measurement noise, so
// the covariance (and with it the gain) is shared: one 3x3 matrix for three axes, a third
// of the work of three filters and exactly their result.
//
// The filter owns the derivatives (v, a) and the covariance; the measured quantity x lives
// with the caller as a nominal value plus a zero-mean error. That is the error-state form
// (Sola 2017, "Quaternion kinematics for the error-state Kalman filter", sec. 5): for
// orientation the nominal is a unit quaternion q and the error a world-frame rotation
// vector dtheta, q_true = exp(dtheta) q; for position the nominal is p and the error dp.
// propagate() returns the nominal's motion over dt, update() the correction to inject
// into it; after the injection the error is zero again (the reset Jacobian is taken as
// identity, exact to first order).
//
// Model (per axis), with optional first-order decays (Ornstein-Uhlenbeck velocity, Singer
// acceleration):
//   x' = v,  v' = -v/Tv + a,  a' = -a/Ta + w      (CA: w is white jerk, density q)
//   x' = v,  v' = -v/Tv + w                        (CV: a = 0, w white acceleration)
// Discrete transition F(dt) = [[1, gv, ga], [0, ev, va], [0, 0, ea]] with
//   gv = Tv (1 - e^{-dt/Tv}), ev = e^{-dt/Tv}, va = Ta (1 - e^{-dt/Ta}), ea = e^{-dt/Ta},
//   ga = Ta (dt - va)                               (-> dt, 1, dt, 1, dt^2/2 without decay)
// exact without velocity decay; process noise Q(dt) is the undecayed white-noise integral
//   CA: q [[dt^5/20, dt^4/8, dt^3/6], [dt^4/8, dt^3/3, dt^2/2], [dt^3/6, dt^2/2, dt]]
//   CV: q [[dt^3/3, dt^2/2], [dt^2/2, dt]]
// (Bar-Shalom, Li, Kirubarajan 2001, sec. 6.2-6.3). dt = 0 leaves everything unchanged,
// so two measurements of one instant are fused as such.
#include <glm/glm.hpp>

namespace parallax {

struct KinematicModel {
    bool acceleration = false;      // CA (x, v, a) when true, CV (x, v) otherwise
    double process_noise = 1.0;     // q: jerk (CA) or acceleration (CV) density, unit^2 / s^5 or s^3
    double velocity_decay_s = 0.0;  // Tv; <= 0: none
    double accel_decay_s = 0.0;     // Ta; <= 0: none (CA only)
    // Decay of the acceleration in predictions only (displacement()); < 0: Ta. Lets the
    // filter estimate a slowly varying acceleration yet extrapolate it damped, as heads
    // that accelerate mostly stop soon (regression_predictor.hpp's T_a).
    double predict_accel_decay_s = -1.0;
};

using Covariance3 = glm::dmat3;  // glm is column-major: P[col][row]; P is symmetric anyway

class KinematicFilter {
public:
    explicit KinematicFilter(const KinematicModel& model = {});

    // Forgets the motion: v = a = 0, covariance diag(x_var, v_var, a_var).
    void reset(double x_var, double v_var, double a_var);
    // Advances v, a and P by dt >= 0 seconds with the process noise scaled by q_scale;
    // returns how far the nominal x moves (the caller adds it to its nominal).
    glm::dvec3 propagate(double dt, double q_scale = 1.0);
    // Innovation variance per axis for measurement noise variance r.
    double innovation_variance(double r) const { return P_[0][0] + r; }
    // Measurement update with innovation z = measured x - nominal x (per axis) and noise r;
    // returns the correction to add to the nominal x.
    glm::dvec3 update(const glm::dvec3& z, double r);
    // Motion of x over h >= 0 seconds under the current v, a (no process noise).
    glm::dvec3 displacement(double h) const;

    const KinematicModel& model() const { return model_; }
    const glm::dvec3& velocity() const { return v_; }
    const glm::dvec3& acceleration() const { return a_; }
    const Covariance3& covariance() const { return P_; }
    // IMM mixing overwrites the state and covariance.
    void set_state(const glm::dvec3& v, const glm::dvec3& a, const Covariance3& P);

private:
    glm::dmat3 transition(double dt, double accel_decay_s) const;

    KinematicModel model_;
    glm::dvec3 v_{0.0}, a_{0.0};
    Covariance3 P_{1.0};
};

}  // namespace parallax
