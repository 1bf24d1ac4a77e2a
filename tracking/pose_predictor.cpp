#include "tracking/pose_predictor.hpp"

#include <cmath>
#include <stdexcept>

#include "tracking/quaternion_math.hpp"

namespace parallax {

Pose extrapolate(const Pose& pose, const Motion& motion, double dt_s) {
    if (dt_s == 0.0) return pose;  // exactly the input, not a renormalised copy of it
    Pose out;
    out.position = pose.position + motion.linear_velocity * dt_s;
    out.orientation = renormalized(quat_exp(motion.angular_velocity * dt_s) * pose.orientation);
    return out;
}

double horizon_seconds(int64_t from_ns, int64_t to_ns) {
    if (to_ns < from_ns)
        throw std::invalid_argument("prediction target " + std::to_string(to_ns) + " ns is before the last sample " +
                                    std::to_string(from_ns) + " ns (negative horizon)");
    int64_t diff = 0;
    if (__builtin_sub_overflow(to_ns, from_ns, &diff)) throw std::overflow_error("prediction horizon overflows int64 ns");
    return static_cast<double>(diff) * 1e-9;
}

bool is_valid_pose(const Pose& pose) {
    const glm::dquat& q = pose.orientation;
    const double n2 = glm::dot(q, q);  // NaN or inf anywhere in q makes this non-finite
    if (!std::isfinite(n2) || std::abs(std::sqrt(n2) - 1.0) > kMaxQuaternionNormError) return false;
    return std::isfinite(pose.position.x) && std::isfinite(pose.position.y) && std::isfinite(pose.position.z);
}

bool PredictorBase::observe(const PoseSample& sample) {
    if (last_ && sample.t_ns < last_->t_ns)
        throw std::invalid_argument("predictor sample at " + std::to_string(sample.t_ns) +
                                    " ns is before the previous one at " + std::to_string(last_->t_ns) + " ns");
    if (!is_valid_pose(sample.pose)) {
        ++rejected_;  // hold: the last good sample and the motion estimate stay as they were
        return false;
    }
    PoseSample s = sample;
    s.pose.orientation = renormalized(s.pose.orientation);
    if (last_) s.pose.orientation = same_hemisphere(s.pose.orientation, last_->pose.orientation);
    on_observe(s);
    last_ = s;
    return true;
}

Pose PredictorBase::predict(int64_t target_ns) const {
    if (!last_) return Pose{};
    const double dt = horizon_seconds(last_->t_ns, target_ns);
    if (dt == 0.0) return last_->pose;
    return extrapolate_last(last_->pose, dt);
}

void PredictorBase::reset() {
    last_.reset();
    rejected_ = 0;
    on_reset();
}

}  // namespace parallax
