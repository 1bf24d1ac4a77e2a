#pragma once
// The cost/error curve of `parallax tradeoff` as a PNG: one numbered point per setting,
// joined in ladder order (cheapest to dearest), cost in ms on x, error on y, and a legend
// that maps each number to its setting. Points with a series name make one curve per
// series, each in its own colour with its own legend line. Numbers are placed so that none
// covers another number or a point's marker (settings of nearly equal cost and error sit
// side by side).
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/frame/plot_canvas.hpp"

namespace parallax {

struct CurvePoint {
    std::string label;
    double x = 0.0;  // cost, ms
    double y = 0.0;  // error (e.g. PSNR in dB); must be finite
    std::string series = {};  // empty: the one curve (an initializer, so {label, x, y} stays warning-free)
};

struct CurvePlotOptions {
    int width = 1000;
    int height = 640;  // grown where the legend needs more
    // Cost on a logarithmic axis (ticks 1-2-5 per decade): for ladders whose costs span
    // decades, where a linear axis from 0 crowds the cheap settings into its first tick.
    bool log_x = false;
    std::string title;
    std::string x_label;  // with its unit, e.g. "shadow + forward GPU ms (median)"
    std::string y_label;
};

// Where draw_curve_plot puts things (inclusive pixel rectangles), for tests.
struct CurvePlotLayout {
    int width = 0, height = 0;  // the image's: options' size, taller where the legend needs it
    PlotRect title;
    PlotRect plot;           // the axes' frame
    PlotRect x_label, y_label;
    PlotRect legend;
    std::vector<PlotRect> markers;  // per point, in input order
    std::vector<PlotRect> numbers;  // per point: its number's box beside the marker
};

// Throws std::invalid_argument without points or with a non-finite coordinate.
CurvePlotLayout layout_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options);
RgbaImage draw_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options);
void write_curve_plot(const std::filesystem::path& path, const std::vector<CurvePoint>& points,
                      const CurvePlotOptions& options);

}  // namespace parallax
