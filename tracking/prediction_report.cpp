#include "tracking/prediction_report.hpp"

#include <cstdio>

#include "tracking/predictor_registry.hpp"

namespace parallax {
namespace {

nlohmann::json stats_json(const ErrorStats& s) {
    return {{"p50", s.p50}, {"p95", s.p95}, {"p99", s.p99}, {"max", s.max}, {"mean", s.mean}, {"count", s.count}};
}

}  // namespace

nlohmann::json prediction_report_json(const std::string& trace_name, size_t samples,
                                      const std::vector<PredictionResult>& results) {
    nlohmann::json out = {{"trace", trace_name}, {"samples", samples}, {"default_model", default_predictor_model()}};
    nlohmann::json list = nlohmann::json::array();
    for (const auto& r : results)
        list.push_back({{"model", r.model},
                        {"horizon_ms", r.horizon_ms},
                        {"angular_deg", stats_json(r.angular_deg)},
                        {"position_mm", stats_json(r.position_mm)}});
    out["results"] = std::move(list);
    return out;
}

nlohmann::json multi_trace_report_json(const std::vector<std::string>& trace_names, const std::vector<size_t>& samples,
                                       const std::vector<std::vector<PredictionResult>>& per_trace,
                                       const std::vector<PredictionResult>& pooled) {
    nlohmann::json traces = nlohmann::json::array();
    size_t total = 0;
    for (size_t i = 0; i < trace_names.size(); ++i) {
        traces.push_back(prediction_report_json(trace_names[i], samples[i], per_trace[i]));
        total += samples[i];
    }
    nlohmann::json pooled_json = prediction_report_json("pooled", total, pooled);
    pooled_json.erase("default_model");
    for (auto& t : traces) t.erase("default_model");
    return {{"default_model", default_predictor_model()}, {"traces", std::move(traces)}, {"pooled", std::move(pooled_json)}};
}

std::string prediction_table(const std::vector<PredictionResult>& results) {
    std::string out =
        "model                   h(ms) | ang p50   p95   p99   max (deg) | pos p50   p95   p99   max (mm)\n";
    char line[256];
    for (const auto& r : results) {
        const auto& a = r.angular_deg;
        const auto& p = r.position_mm;
        std::snprintf(line, sizeof line, "%-22s %6.1f | %7.3f %5.3f %5.3f %6.2f     | %7.2f %5.2f %5.2f %6.2f\n",
                      r.model.c_str(), r.horizon_ms, a.p50, a.p95, a.p99, a.max, p.p50, p.p95, p.p99, p.max);
        out += line;
    }
    return out;
}

}  // namespace parallax
