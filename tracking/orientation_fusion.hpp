#pragma once
// Head orientation from a 6-axis IMU: gyro integration on the quaternion exponential map,
// corrected towards the accelerometer's gravity direction while the head is near rest,
// with the gyro bias learned during rest (a complementary filter in Mahony's form).
//
//   q <- q * exp((gyro - bias + Kp * e) * dt)     body-frame rate, renormalised each step
//   e  = (a / |a|) x (conj(q) * up)                 tilt error, body frame (0 when aligned)
//   at rest: bias <- bias + (dt / tau_bias) * (gyro - bias)
//
// "Near rest" means | |a| - g | < accel_tolerance and |gyro - bias| < rest_rate for at
// least rest_hold_s: under motion the accelerometer also measures linear acceleration and
// must not be mistaken for gravity. Yaw (rotation about gravity) is unobservable with
// gyro + accelerometer: e has no component about `up`, so yaw drifts with the residual
// gyro bias; docs/tracking.md gives the drift measured. The IMU frame is taken to be the
// head frame (x right, y up, z back), world +Y up.
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace parallax {

struct FusionConfig {
    double gravity = 9.80665;          // m/s^2
    double tilt_gain = 2.0;            // Kp at rest, 1/s: tilt error decays with ~0.5 s time constant
    double accel_tolerance = 0.5;      // m/s^2 around g still counted as "only gravity"
    double rest_rate = 0.1;            // rad/s (~6 deg/s): gyro quieter than this may be at rest
    double rest_hold_s = 0.2;          // rest must last this long before corrections apply
    double bias_rate = 0.02;           // rad/s: only learn bias when quieter still (~1.1 deg/s)
    double bias_time_constant_s = 2.0; // tau_bias
    double max_bias = 0.1;             // rad/s: a larger "bias" is motion, not offset
};

class OrientationFusion {
public:
    explicit OrientationFusion(FusionConfig config = {}) : config_(config) {}

    // One IMU sample held for dt_s seconds (dt_s <= 0 only re-levels the first sample).
    void update(const glm::dvec3& gyro, const glm::dvec3& accel, double dt_s);

    glm::dquat orientation() const { return q_; }  // head-local to world
    glm::dvec3 gyro_bias() const { return bias_; }
    bool at_rest() const { return rest_time_s_ >= config_.rest_hold_s; }
    bool initialized() const { return initialized_; }
    // World-frame angular velocity of the last update, bias removed.
    glm::dvec3 angular_velocity_world() const;

    void set_orientation(const glm::dquat& q) { q_ = q; initialized_ = true; }
    void reset();

private:
    void level_from_accel(const glm::dvec3& accel);
    void track_rest(const glm::dvec3& gyro, const glm::dvec3& accel, double dt_s);

    FusionConfig config_;
    glm::dquat q_{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 bias_{0.0};
    glm::dvec3 last_rate_{0.0};
    double rest_time_s_ = 0.0;
    bool initialized_ = false;
};

}  // namespace parallax
