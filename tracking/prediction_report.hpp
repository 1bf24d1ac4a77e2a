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
std::string prediction_table(const std::vector<PredictionResult>& results);

}  // namespace parallax
