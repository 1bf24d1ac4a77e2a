#include "tracking/constant_velocity_predictor.hpp"

#include "tracking/quaternion_math.hpp"

namespace parallax {

void ConstantVelocityPredictor::on_observe(const PoseSample& s) {
    const auto& prev = last();
    if (!prev) return;
    const double dt = horizon_seconds(prev->t_ns, s.t_ns);
    if (dt == 0.0) return;  // a second measurement of the same instant: keep the rates
    // World-frame rotation from the previous orientation to this one, per second.
    const glm::dquat delta = s.pose.orientation * glm::conjugate(prev->pose.orientation);
    motion_.angular_velocity = quat_log(delta) / dt;
    motion_.linear_velocity = (s.pose.position - prev->pose.position) / dt;
}

}  // namespace parallax
