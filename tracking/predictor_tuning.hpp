#pragma once
// The documented parameter search behind the Kalman family's constants
// (`parallax predict --tune`, docs/tracking.md "Choosing the parameters").
//
// Measure (issue 13's targets, as one number, lower is better): on each trace, against
// hold on the same trace,
//   score = mean(p50@30 / hold p50@30, p99@30 / hold p99@30, p99@50 / hold p99@50)
//         + 10 * sum over h in {10, 20} ms, p in {p50, p95, p99} of max(0, p / hold p - 1)
// (angular error; the penalty makes "worse than hold at a short horizon" cost more than
// any gain at 30 ms can buy back); the model's measure is the mean over the traces, so
// every trace counts the same however long it is. hold scores 1 everywhere.
//
// Search: coordinate descent from the committed values. Each round tries, for every
// parameter in turn, the value times/divided by `ratio` (log-scale parameters) or
// plus/minus `step` (linear ones), clamped to the parameter's range, keeps any that
// lowers the measure, and repeats; a round without improvement halves the steps
// (ratio -> sqrt(ratio)). Deterministic: the same traces give the same result.
#include <string>
#include <vector>

#include "tracking/predictor_params.hpp"
#include "tracking/trace.hpp"

namespace parallax {

struct TraceScore {
    double score = 0.0;            // the measure on this trace
    double p50_30 = 0.0, p99_30 = 0.0, p99_50 = 0.0;  // ratios to hold
    double short_penalty = 0.0;    // the 10/20 ms term
};

// The measure for one predictor (built fresh per trace) on each trace, and their mean.
struct ModelScore {
    std::string model;
    std::vector<TraceScore> per_trace;
    double mean = 0.0;
};

class PredictorScorer {
public:
    explicit PredictorScorer(std::vector<const Trace*> traces);
    ModelScore score(const std::string& model_name, PosePredictor& predictor) const;

private:
    struct HoldRef {
        double p50_30, p99_30, p99_50;
        double short_p[2][3];  // [10, 20 ms][p50, p95, p99]
    };
    std::vector<const Trace*> traces_;
    std::vector<HoldRef> hold_;
};

struct TuningStep {
    std::string param;
    double value = 0.0;
    double measure = 0.0;
};
struct TuningResult {
    std::string model;
    ParamList params;            // the best found
    double start_measure = 0.0;  // of the committed values
    ModelScore best;
    std::vector<TuningStep> accepted;  // every improvement, in order
    int evaluations = 0;
};

struct TuningOptions {
    double ratio = 4.0;  // first multiplicative step of log-scale parameters
    int max_rounds = 12;
    int min_halvings = 3;  // stop after the steps were halved this often without gain
};

TuningResult tune_model(const std::string& model, const PredictorScorer& scorer, const TuningOptions& options = {});

}  // namespace parallax
