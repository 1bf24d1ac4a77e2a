#include "tracking/prediction_evaluator.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

double percentile(const std::vector<double>& sorted, double p) {
    const double pos = p * static_cast<double>(sorted.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(pos));
    const size_t hi = std::min(lo + 1, sorted.size() - 1);
    return sorted[lo] + (sorted[hi] - sorted[lo]) * (pos - static_cast<double>(lo));
}

struct HorizonErrors {
    int64_t horizon_ns = 0;
    size_t hint = 0;  // sequential search position in the trace
    std::vector<double> angular_deg;
    std::vector<double> position_mm;
};

void score_model(const Trace& trace, PosePredictor& predictor, std::vector<HorizonErrors>& horizons) {
    const int64_t end_ns = trace.samples.back().t_ns;
    for (const PoseSample& s : trace.samples) {
        predictor.observe(s);
        for (HorizonErrors& h : horizons) {
            if (end_ns - s.t_ns < h.horizon_ns) continue;  // truth unknown past the end
            const int64_t target = s.t_ns + h.horizon_ns;
            const Pose predicted = predictor.predict(target);
            const Pose truth = pose_at(trace, target, &h.hint);
            h.angular_deg.push_back(glm::degrees(rotation_angle_between(predicted.orientation, truth.orientation)));
            h.position_mm.push_back(glm::length(predicted.position - truth.position) * 1000.0);
        }
    }
}

}  // namespace

ErrorStats summarize_errors(std::vector<double> values) {
    ErrorStats st;
    st.count = values.size();
    if (values.empty()) return st;
    std::sort(values.begin(), values.end());
    st.p50 = percentile(values, 0.50);
    st.p95 = percentile(values, 0.95);
    st.p99 = percentile(values, 0.99);
    st.max = values.back();
    double sum = 0.0;
    for (double v : values) sum += v;
    st.mean = sum / static_cast<double>(values.size());
    return st;
}

std::vector<PredictionResult> evaluate_predictors(const Trace& trace, const std::vector<std::string>& models,
                                                  const std::vector<double>& horizons_ms) {
    std::vector<double> sorted_h = horizons_ms;
    std::sort(sorted_h.begin(), sorted_h.end());
    for (double h : sorted_h)
        if (!(h >= 0.0) || h > 60'000.0)
            throw InputError("--horizon-ms: " + std::to_string(h) + " is not a horizon in 0..60000 ms");
    std::vector<PredictionResult> results;
    for (const std::string& name : models) {
        auto predictor = make_predictor(name);
        std::vector<HorizonErrors> horizons;
        for (double h : sorted_h) horizons.push_back({static_cast<int64_t>(std::llround(h * 1e6)), 0, {}, {}});
        score_model(trace, *predictor, horizons);
        for (size_t i = 0; i < horizons.size(); ++i)
            results.push_back({name, sorted_h[i], summarize_errors(std::move(horizons[i].angular_deg)),
                               summarize_errors(std::move(horizons[i].position_mm))});
    }
    return results;
}

}  // namespace parallax
