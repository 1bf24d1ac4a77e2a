#include "tracking/innovation_noise.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {

InnovationNoiseEstimator::InnovationNoiseEstimator(const NoiseAdaptation& config) : config_(config) { reset(); }

void InnovationNoiseEstimator::reset() {
    r_ = config_.initial_r;
    lambda_ = 1.0;
    previous_ = glm::dvec3(0.0);
    lag0_ema_ = lag1_ema_ = 0.0;
}

bool InnovationNoiseEstimator::within_gate(const glm::dvec3& d, double S) const {
    return S > 0.0 && glm::dot(d, d) / S <= config_.gate_nis;
}

double InnovationNoiseEstimator::track_whiteness(const glm::dvec3& d) {
    const double f = config_.forgetting;
    lag0_ema_ = f * lag0_ema_ + (1.0 - f) * glm::dot(d, d);
    lag1_ema_ = f * lag1_ema_ + (1.0 - f) * glm::dot(d, previous_);
    previous_ = d;
    return lag0_ema_ > 0.0 ? std::clamp(lag1_ema_ / lag0_ema_, -1.0, 1.0) : 0.0;
}

void InnovationNoiseEstimator::observe_measurement(double sample, bool within_gate, const glm::dvec3& innovation) {
    if (!std::isfinite(sample) || !std::isfinite(glm::dot(innovation, innovation))) return;  // never learn a NaN
    const double rho = track_whiteness(innovation);
    // A manoeuvre (outside the gate) or a lagging filter (innovations that keep their sign)
    // is not sensor noise: covariance matching only holds for white innovations.
    if (!within_gate || rho > config_.max_whiteness_for_r) return;
    const double f = config_.forgetting;
    r_ = std::clamp(f * r_ + (1.0 - f) * std::max(sample, config_.min_r), config_.min_r, config_.max_r);
}

void InnovationNoiseEstimator::observe(const glm::dvec3& d, double S) {
    const bool gated = within_gate(d, S);
    observe_measurement(glm::dot(d, d) / 3.0 - (S - r_), gated, d);
    if (!config_.adapt_process || !std::isfinite(glm::dot(d, d))) return;
    if (!gated) {
        lambda_ = std::min(lambda_ * glm::dot(d, d) / (3.0 * S), config_.max_process_scale);
        return;
    }
    const double rho = lag0_ema_ > 0.0 ? std::clamp(lag1_ema_ / lag0_ema_, -1.0, 1.0) : 0.0;
    lambda_ = std::clamp(lambda_ * std::exp((1.0 - config_.forgetting) * config_.process_gain * rho),
                         config_.min_process_scale, config_.max_process_scale);
}

}  // namespace parallax
