#pragma once
// The `parallax predict` outputs: a JSON report (shape in docs/tracking.md) and a
// plain-text table for the terminal.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tracking/prediction_evaluator.hpp"

namespace parallax {

nlohmann::json prediction_report_json(const std::string& trace_name, size_t samples,
                                      const std::vector<PredictionResult>& results);
// Several traces: {"default_model", "traces": [one prediction_report_json per trace],
// "pooled": the same shape with "trace": "pooled" and the summed sample count}.
nlohmann::json multi_trace_report_json(const std::vector<std::string>& trace_names, const std::vector<size_t>& samples,
                                       const std::vector<std::vector<PredictionResult>>& per_trace,
                                       const std::vector<PredictionResult>& pooled);
std::string prediction_table(const std::vector<PredictionResult>& results);

}  // namespace parallax
