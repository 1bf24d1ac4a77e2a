#pragma once
// Velocity (and optionally acceleration) from a least-squares polynomial fitted over a
// short window of recent samples, extrapolated with damping. Fitting several samples
// averages out per-sample noise and timestamp jitter that a two-sample difference
// amplifies; the quadratic term removes the lag a straight line has when the head
// accelerates (a line's slope is the velocity at the window's middle, not its end);
// damping shrinks the extrapolation at long horizons, where heads decelerate more often
// than not.
//
//   r_i = log(q_i * conj(q_last))   world-frame rotation vector of sample i relative to the
//                                   last sample, at tau_i = t_i - t_last <= 0
//   r(tau) ~ a + w tau [+ c tau^2]  ordinary least squares over the window; w is the
//                                   angular velocity now, 2c the angular acceleration
//   r(h) = w Tv (1 - e^{-h/Tv}) + 2c Ta (h - Ta (1 - e^{-h/Ta}))
//                                   velocity decaying with time constant Tv, acceleration
//                                   decaying with Ta (both -> w h + c h^2 for small h)
//   q(h) = exp(r(h)) q_last
//
// Each fitted coefficient b is shrunk by |b|^2 / (|b|^2 + var(b)), var from the fit's
// residuals: on a clean trace that changes nothing, on a noisy one it fades the noisy
// velocity/acceleration towards hold instead of multiplying noise by the horizon.
//
// Position uses the same fit on p_i - p_last. The intercept a absorbs noise in the last
// sample; the prediction still starts from the last sample itself, so h = 0 returns it.
#include <cstdint>
#include <array>
#include <deque>
#include <vector>

#include "tracking/pose_predictor.hpp"

namespace parallax {

struct RegressionConfig {
    // Defaults: tuned on the shared OptiTrack trace and on it with 0.1 deg noise + 3 ms
    // jitter added (docs/performance.md, "Tracking"); both must beat hold.
    int64_t window_ns = 100'000'000; // fit samples at most this much older than the last
    size_t max_samples = 64;         // cap for high-rate sources (IMU at 1 kHz)
    bool quadratic = true;           // fit acceleration too
    double velocity_damping_s = 0.0; // Tv; <= 0: no damping
    double accel_damping_s = 0.02;    // Ta; <= 0: no damping
    double recency_s = 0.02;         // weights e^{tau/recency}: favour recent samples; <= 0: uniform
    double shrinkage = 3.0;          // scale on the noise variance in the shrinkage; 0: none
};

class RegressionPredictor final : public PredictorBase {
public:
    explicit RegressionPredictor(std::string name, RegressionConfig config = {});
    std::string name() const override { return name_; }

protected:
    void on_observe(const PoseSample& sample) override;
    void on_reset() override;
    Pose extrapolate_last(const Pose& last, double dt_s) const override;

private:
    // Per-axis polynomial coefficients of the fit: value(tau) = c0 + c1 tau + c2 tau^2.
    struct Fit {
        glm::dvec3 velocity{0.0};
        glm::dvec3 half_accel{0.0};  // c2
    };
    struct Point {
        double tau;        // seconds relative to the last sample (<= 0)
        double weight;
        glm::dvec3 value;  // rotation vector or position offset
    };
    using Matrix3Ref = std::array<std::array<double, 3>, 3>;
    void fit();
    Fit fit_channel(const std::vector<Point>& pts, const Matrix3Ref& inverse, int terms) const;
    glm::dvec3 displacement(const Fit& f, double h) const;

    std::string name_;
    RegressionConfig config_;
    std::deque<PoseSample> window_;
    Fit rotation_, translation_;
};

}  // namespace parallax
