#pragma once
// `parallax predict`'s error-vs-horizon plot (PNG beside the JSON report): two panels,
// median (p50) and 99th percentile (p99) of the angular error, each with its own y scale
// from 0 (deg) and the horizon on x from 0 (ms); one colour per model, square markers at
// the evaluated horizons. The legend has its own column right of the panels, so it never
// covers a curve.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/frame/plot_canvas.hpp"
#include "tracking/prediction_evaluator.hpp"

namespace parallax {

struct PredictionPlotLayout {
    PlotRect title, legend;
    PlotRect plots[2], panel_titles[2], x_labels[2], y_labels[2];  // p50, p99
    std::vector<PlotRect> tick_labels;  // x ticks then y ticks
};

// Throws std::invalid_argument without results or with a non-finite error.
PredictionPlotLayout layout_prediction_plot(const std::vector<PredictionResult>& results, const std::string& title);
RgbaImage draw_prediction_plot(const std::vector<PredictionResult>& results, const std::string& title);
void write_prediction_plot(const std::filesystem::path& path, const std::vector<PredictionResult>& results,
                           const std::string& title);

}  // namespace parallax
