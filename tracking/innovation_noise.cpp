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

void InnovationNoiseEstimator::observe_measurement(double sample, bool within_gate) {
    if (!within_gate || !std::isfinite(sample)) return;  // never learn a manoeuvre or a NaN as noise
    const double f = config_.forgetting;
    r_ = std::clamp(f * r_ + (1.0 - f) * std::max(sample, config_.min_r), config_.min_r, config_.max_r);
}

void InnovationNoiseEstimator::observe(const glm::dvec3& d, double S) {
    const bool gated = within_gate(d, S);
    observe_measurement(glm::dot(d, d) / 3.0 - (S - r_), gated);
    if (!config_.adapt_process || !std::isfinite(glm::dot(d, d))) return;
    if (!gated) {
        lambda_ = std::min(lambda_ * glm::dot(d, d) / (3.0 * S), config_.max_process_scale);
        previous_ = d;
        return;
    }
    const double f = config_.forgetting;
    lag0_ema_ = f * lag0_ema_ + (1.0 - f) * glm::dot(d, d);
    lag1_ema_ = f * lag1_ema_ + (1.0 - f) * glm::dot(d, previous_);
    previous_ = d;
    if (!(lag0_ema_ > 0.0)) return;
    const double rho = std::clamp(lag1_ema_ / lag0_ema_, -1.0, 1.0);
    lambda_ = std::clamp(lambda_ * std::exp((1.0 - f) * config_.process_gain * rho), config_.min_process_scale,
                         config_.max_process_scale);
}

}  // namespace parallax
