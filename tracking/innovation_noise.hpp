#pragma once
// Online noise estimates from a Kalman filter's own innovations, so that one set of
// constants serves a clean motion-capture stream and a noisy headset log alike. The
// innovation d (measured - predicted, per sample) carries both noises, and they are told
// apart by two of its statistics:
//
// Measurement noise, by covariance matching (Myers & Tapley 1976; the "innovation-based"
// R of Mohamed & Schwarz 1999): E[d d^T] = H P- H^T + R, so per axis
//   R_k = f R_{k-1} + (1 - f) max(min_r, |d|^2 / 3 - P-_xx)
// Process noise, by the innovations' whiteness (Mehra 1970): an optimal filter's
// innovations are white; a filter whose model is too stiff (Q too small) lags, so
// consecutive innovations share a sign (lag-1 correlation rho > 0), one that follows the
// noise (Q too large) alternates (rho < 0). A scale lambda on the model's Q is steered by
//   rho = EMA_f(d_k . d_{k-1}) / EMA_f(|d_k|^2),   log lambda += (1 - f) * gain * rho
// clamped to [min, max].
// R learns only while rho < 0.2: a lagging filter's innovations are large and share their
// sign, and matching them as noise would inflate R, which slows the filter, which makes it
// lag more (found on a noise-free 1 kHz trace of 600 deg/s turns: R ran to its bound).
// Gating: an innovation beyond the 99.9 % point of its chi-square (3 dof, NIS = |d|^2/S >
// 16.27) is a manoeuvre or a glitch, not noise: it does not enter R (a head turning fast
// must not be learned as a noisy sensor), and it multiplies lambda by NIS / 3 at once, so
// the filter catches up within a few samples instead of over the EMA's memory.
#include <glm/glm.hpp>

namespace parallax {

struct NoiseAdaptation {
    double forgetting = 0.98;     // f per sample (memory of about 1 / (1 - f) samples)
    double initial_r = 1e-6;      // measurement variance before any data, unit^2
    double min_r = 1e-12, max_r = 1e-2;
    bool adapt_process = true;    // false: lambda stays 1
    double process_gain = 2.0;
    double min_process_scale = 1e-6, max_process_scale = 1e4;
    double gate_nis = 16.27;      // chi-square, 3 dof, 99.9 %
    double max_whiteness_for_r = 0.2;  // R learns only while the lag-1 correlation is below this
};

class InnovationNoiseEstimator {
public:
    explicit InnovationNoiseEstimator(const NoiseAdaptation& config = {});
    void reset();
    // One measurement update: innovation d and its predicted variance S per axis (with
    // the R it was computed with, measurement_variance()).
    void observe(const glm::dvec3& innovation, double innovation_variance);
    // Only the measurement-noise part, from |d|^2 / 3 - P-_xx already formed (the IMM
    // forms it as a probability-weighted sum over its models, whose blend is its process
    // adaptation), whether the innovation passed the gate, and the innovation whose
    // whiteness decides whether R may learn from it.
    void observe_measurement(double noise_sample, bool within_gate, const glm::dvec3& innovation);
    bool within_gate(const glm::dvec3& innovation, double innovation_variance) const;
    double measurement_variance() const { return r_; }
    double process_scale() const { return lambda_; }

private:
    double track_whiteness(const glm::dvec3& innovation);  // returns rho

    NoiseAdaptation config_;
    double r_ = 0.0;
    double lambda_ = 1.0;
    glm::dvec3 previous_{0.0};
    double lag0_ema_ = 0.0, lag1_ema_ = 0.0;
};

}  // namespace parallax
