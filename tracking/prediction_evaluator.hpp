#pragma once
// Scores predictors on a trace, as `parallax predict` reports: for every sample i, the
// model has seen samples 0..i and predicts the pose at t_i + h; the truth is the trace's
// own pose at that time (slerp/lerp between samples). Targets past the trace's end are
// not scored. Errors: the rotation angle between prediction and truth (degrees) and the
// position distance (mm).
#include <cstdint>
#include <string>
#include <vector>

#include "tracking/trace.hpp"

namespace parallax {

struct ErrorStats {
    double p50 = 0.0, p95 = 0.0, p99 = 0.0, max = 0.0, mean = 0.0;
    size_t count = 0;
};

// Percentiles by linear interpolation between order statistics (numpy's default).
ErrorStats summarize_errors(std::vector<double> values);

struct PredictionResult {
    std::string model;
    double horizon_ms = 0.0;
    ErrorStats angular_deg;
    ErrorStats position_mm;
};

// One result per (model, horizon), models in the given order, horizons ascending within.
// Unknown model names throw InputError; horizons must be >= 0 (InputError otherwise).
std::vector<PredictionResult> evaluate_predictors(const Trace& trace, const std::vector<std::string>& models,
                                                  const std::vector<double>& horizons_ms);

}  // namespace parallax
