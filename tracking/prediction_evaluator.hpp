#pragma once
// Scores predictors on a trace, as `parallax predict` reports: for every sample i, the
// model has seen samples 0..i and predicts the pose at t_i + h; the truth is the trace's
// own pose at that time (slerp/lerp between samples). Targets past the trace's end are
// not scored. Errors: the rotation angle between prediction and truth (degrees) and the
// position distance (mm).
#include <cstdint>
#include <string>
#include <vector>

#include "tracking/pose_predictor.hpp"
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

// Every scored error of one predictor at one horizon, in trace order.
struct HorizonErrors {
    double horizon_ms = 0.0;
    std::vector<double> angular_deg, position_mm;
};
// The horizons sorted ascending; InputError for one outside 0..60000 ms.
std::vector<double> checked_horizons(std::vector<double> horizons_ms);
// Runs `predictor` (reset first) over the trace; horizons as checked_horizons returns them.
std::vector<HorizonErrors> collect_errors(const Trace& trace, PosePredictor& predictor,
                                          const std::vector<double>& sorted_horizons_ms);

// Several traces at once: each trace's results and the pooled ones (every error of every
// trace in one distribution, so a long trace weighs more than a short one).
struct MultiTraceResults {
    std::vector<std::vector<PredictionResult>> per_trace;  // in the order of the traces
    std::vector<PredictionResult> pooled;
};
MultiTraceResults evaluate_predictors_on(const std::vector<const Trace*>& traces,
                                         const std::vector<std::string>& models,
                                         const std::vector<double>& horizons_ms);

}  // namespace parallax
