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
