#pragma once
// The cost/error curve of `parallax tradeoff` as a PNG: one labelled point per setting,
// joined in ladder order (cheapest to dearest), cost in ms on x, error on y.
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/frame/plot_canvas.hpp"

namespace parallax {

struct CurvePoint {
    std::string label;
    double x = 0.0;  // cost, ms
    double y = 0.0;  // error (e.g. PSNR in dB); must be finite
};

struct CurvePlotOptions {
    int width = 1000;
    int height = 640;
    std::string title;
    std::string x_label;
    std::string y_label;
};

// Throws std::invalid_argument without points or with a non-finite coordinate.
RgbaImage draw_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options);
void write_curve_plot(const std::filesystem::path& path, const std::vector<CurvePoint>& points,
                      const CurvePlotOptions& options);

}  // namespace parallax
