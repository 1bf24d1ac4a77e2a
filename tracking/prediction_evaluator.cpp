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

// Where each horizon's truth lookup is in the trace (sequential search).
struct HorizonCursor {
    int64_t horizon_ns = 0;
    size_t hint = 0;
};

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

std::vector<double> checked_horizons(std::vector<double> horizons_ms) {
    std::sort(horizons_ms.begin(), horizons_ms.end());
    for (double h : horizons_ms)
        if (!(h >= 0.0) || h > 60'000.0)
            throw InputError("--horizon-ms: " + std::to_string(h) + " is not a horizon in 0..60000 ms");
    return horizons_ms;
}

std::vector<HorizonErrors> collect_errors(const Trace& trace, PosePredictor& predictor,
                                          const std::vector<double>& sorted_horizons_ms) {
    predictor.reset();
    std::vector<HorizonErrors> out;
    std::vector<HorizonCursor> cursors;
    for (double h : sorted_horizons_ms) {
        out.push_back({h, {}, {}});
        out.back().angular_deg.reserve(trace.samples.size());
        out.back().position_mm.reserve(trace.samples.size());
        cursors.push_back({static_cast<int64_t>(std::llround(h * 1e6)), 0});
    }
    if (trace.samples.empty()) return out;
    const int64_t end_ns = trace.samples.back().t_ns;
    for (const PoseSample& s : trace.samples) {
        predictor.observe(s);
        for (size_t k = 0; k < cursors.size(); ++k) {
            HorizonCursor& c = cursors[k];
            if (end_ns - s.t_ns < c.horizon_ns) continue;  // truth unknown past the end
            const int64_t target = s.t_ns + c.horizon_ns;
            const Pose predicted = predictor.predict(target);
            const Pose truth = pose_at(trace, target, &c.hint);
            out[k].angular_deg.push_back(glm::degrees(rotation_angle_between(predicted.orientation, truth.orientation)));
            out[k].position_mm.push_back(glm::length(predicted.position - truth.position) * 1000.0);
        }
    }
    return out;
}

std::vector<PredictionResult> evaluate_predictors(const Trace& trace, const std::vector<std::string>& models,
                                                  const std::vector<double>& horizons_ms) {
    return evaluate_predictors_on({&trace}, models, horizons_ms).pooled;
}

MultiTraceResults evaluate_predictors_on(const std::vector<const Trace*>& traces,
                                         const std::vector<std::string>& models,
                                         const std::vector<double>& horizons_ms) {
    const std::vector<double> sorted_h = checked_horizons(horizons_ms);
    MultiTraceResults out;
    out.per_trace.resize(traces.size());
    for (const std::string& name : models) {
        auto predictor = make_predictor(name);
        std::vector<HorizonErrors> pooled;
        for (double h : sorted_h) pooled.push_back({h, {}, {}});
        for (size_t t = 0; t < traces.size(); ++t) {
            std::vector<HorizonErrors> errors = collect_errors(*traces[t], *predictor, sorted_h);
            for (size_t k = 0; k < errors.size(); ++k) {
                auto& a = pooled[k].angular_deg;
                auto& p = pooled[k].position_mm;
                a.insert(a.end(), errors[k].angular_deg.begin(), errors[k].angular_deg.end());
                p.insert(p.end(), errors[k].position_mm.begin(), errors[k].position_mm.end());
                out.per_trace[t].push_back({name, sorted_h[k], summarize_errors(std::move(errors[k].angular_deg)),
                                            summarize_errors(std::move(errors[k].position_mm))});
            }
        }
        for (auto& e : pooled)
            out.pooled.push_back(
                {name, e.horizon_ms, summarize_errors(std::move(e.angular_deg)), summarize_errors(std::move(e.position_mm))});
    }
    return out;
}

}  // namespace parallax
