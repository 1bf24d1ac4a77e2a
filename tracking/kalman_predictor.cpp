#include "tracking/kalman_predictor.hpp"

namespace parallax {

KalmanPredictor::KalmanPredictor(std::string name, const KalmanConfig& config)
    : name_(std::move(name)),
      config_(config),
      filter_(config.model),
      rotation_noise_(config.rotation_noise),
      position_noise_(config.position_noise) {}

void KalmanPredictor::start(const Pose& pose) {
    rotation_noise_.reset();
    position_noise_.reset();
    filter_.start(pose, rotation_noise_.measurement_variance(), position_noise_.measurement_variance());
}

void KalmanPredictor::on_observe(const PoseSample& s) {
    const auto& prev = last();
    const double dt = prev ? horizon_seconds(prev->t_ns, s.t_ns) : 0.0;
    if (!prev || dt > config_.max_gap_s) {
        start(s.pose);
        return;
    }
    filter_.propagate(dt, rotation_noise_.process_scale(), position_noise_.process_scale());
    const PoseInnovation in =
        filter_.update(s.pose, rotation_noise_.measurement_variance(), position_noise_.measurement_variance());
    rotation_noise_.observe(in.rotation.innovation, in.rotation.variance);
    position_noise_.observe(in.position.innovation, in.position.variance);
}

void KalmanPredictor::on_reset() { filter_ = PoseKalman(config_.model); }

Pose KalmanPredictor::extrapolate_last(const Pose& last, double dt_s) const {
    return filter_.extrapolate(blend_poses(filter_.nominal(), last, config_.anchor_to_sample), dt_s);
}

}  // namespace parallax
