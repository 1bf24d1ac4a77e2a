#pragma once
// Interacting multiple models (Blom & Bar-Shalom 1988; Bar-Shalom, Li, Kirubarajan 2001,
// sec. 11.6): three error-state pose Kalman filters for three regimes of head motion,
//   still          constant velocity, small process noise, velocity decaying fast
//   smooth pursuit constant velocity, moderate process noise
//   fast turn      constant acceleration (decaying), large process noise
// run side by side; which regime the head is in is a Markov chain that leaves its state
// at switch_rate_hz. Every sample:
//   1. mixing:   c_j = sum_i Pi_ij mu_i, mu_i|j = Pi_ij mu_i / c_j, with
//                Pi_ii = e^{-rate dt}, Pi_ij = (1 - Pi_ii) / 2 (dt = 0: Pi = I);
//                each filter restarts from the mu_i|j-weighted mean of all three (rotation
//                errors log(q_i q_j^-1) averaged in the tangent space at q_j) and covariance
//                sum mu_i|j (P_i + spread_i), the spread averaged over the three axes so
//                that the covariance stays shared by the axes (kinematic_filter.hpp);
//   2. each filter propagates by dt and updates with the sample;
//   3. mu_j = c_j L_j / sum, L_j the Gaussian likelihood of filter j's rotation
//      innovation d_j ~ N(0, S_j I3) (the regimes are regimes of rotation);
//   4. measurement noise: one shared estimate (innovation_noise.hpp, covariance
//      matching) from the mu-weighted |d_j|^2 / 3 - P-_j,xx, skipped when any filter's
//      innovation is outside the gate; the process noise needs no adaptation of its own,
//      the blend of three process noises is it.
// The prediction blends the three filters' extrapolated motions with weights mu_j, from
// the anchor (blend_poses) of the mu-weighted filtered pose and the last sample.
#include <array>

#include "tracking/innovation_noise.hpp"
#include "tracking/pose_kalman.hpp"
#include "tracking/pose_predictor.hpp"

namespace parallax {

inline constexpr size_t kImmModes = 3;

struct ImmConfig {
    std::array<PoseKalmanModel, kImmModes> modes;  // still, smooth pursuit, fast turn
    double switch_rate_hz = 2.0;
    double min_probability = 1e-4;  // floor on mu, so a regime is never ruled out for good
    NoiseAdaptation rotation_noise;
    NoiseAdaptation position_noise;
    double anchor_to_sample = 1.0;
    double max_gap_s = 0.25;
};

class ImmPredictor final : public PredictorBase {
public:
    ImmPredictor(std::string name, const ImmConfig& config);
    std::string name() const override { return name_; }

    // mu: still, smooth pursuit, fast turn; they sum to 1.
    const std::array<double, kImmModes>& mode_probabilities() const { return mu_; }

protected:
    void on_observe(const PoseSample& sample) override;
    void on_reset() override;
    Pose extrapolate_last(const Pose& last, double dt_s) const override;

private:
    void start(const Pose& pose);
    void mix(double dt);
    void combine();

    std::string name_;
    ImmConfig config_;
    std::array<PoseKalman, kImmModes> filters_;
    std::array<double, kImmModes> mu_{};
    InnovationNoiseEstimator rotation_noise_, position_noise_;
    Pose combined_;  // mu-weighted filtered pose, for the anchor
};

}  // namespace parallax
