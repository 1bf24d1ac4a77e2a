#pragma once
// An error-state Kalman filter on orientation (SO(3)) and position with one motion model,
// constant velocity (kalman-cv) or constant acceleration (kalman-ca), whose measurement
// and process noise follow the data (innovation_noise.hpp). The prediction is the
// filter's motion estimate applied from the anchor (blend_poses: the filtered pose, the
// last sample, or between) over the horizon, with the model's own decays.
//
// Irregular steps are what the filter is for: each step propagates by its own dt; dt = 0
// fuses a second measurement of the same instant; a gap longer than max_gap_s (a source
// that stalled) restarts the filter at the new sample, since the rates from before the
// gap say nothing about after it.
#include "tracking/innovation_noise.hpp"
#include "tracking/pose_kalman.hpp"
#include "tracking/pose_predictor.hpp"

namespace parallax {

struct KalmanConfig {
    PoseKalmanModel model;
    NoiseAdaptation rotation_noise;  // rad^2
    NoiseAdaptation position_noise;  // m^2
    double anchor_to_sample = 1.0;   // blend_poses t
    double max_gap_s = 0.25;
};

class KalmanPredictor final : public PredictorBase {
public:
    KalmanPredictor(std::string name, const KalmanConfig& config);
    std::string name() const override { return name_; }

    const PoseKalman& filter() const { return filter_; }
    double rotation_noise_variance() const { return rotation_noise_.measurement_variance(); }

protected:
    void on_observe(const PoseSample& sample) override;
    void on_reset() override;
    Pose extrapolate_last(const Pose& last, double dt_s) const override;

private:
    void start(const Pose& pose);

    std::string name_;
    KalmanConfig config_;
    PoseKalman filter_;
    InnovationNoiseEstimator rotation_noise_, position_noise_;
};

}  // namespace parallax
