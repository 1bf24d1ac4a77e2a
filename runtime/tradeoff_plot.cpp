#include "runtime/tradeoff_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace parallax {
namespace {

constexpr PlotColor kCurve{30, 90, 200, 255};
constexpr PlotColor kPoint{210, 40, 40, 255};
constexpr PlotColor kText{20, 20, 20, 255};
constexpr PlotColor kLabelBox{255, 255, 255, 255};
constexpr int kTextScale = 2;

// A value range padded a little and widened to whole ticks of a 1-2-5 step.
struct Axis {
    double lo = 0.0, hi = 1.0, step = 1.0;

    static Axis around(double lo, double hi) {
        if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
        const double raw = (hi - lo) / 5.0;
        const double decade = std::pow(10.0, std::floor(std::log10(raw)));
        const double step = raw <= decade ? decade : raw <= 2 * decade ? 2 * decade : raw <= 5 * decade ? 5 * decade : 10 * decade;
        return {std::floor(lo / step) * step, std::ceil(hi / step) * step, step};
    }
    double t(double v) const { return (v - lo) / (hi - lo); }
};

struct Frame {
    int left, top, right, bottom;
    Axis x, y;
    int px(double v) const { return left + static_cast<int>(std::lround(x.t(v) * (right - left))); }
    int py(double v) const { return bottom - static_cast<int>(std::lround(y.t(v) * (bottom - top))); }
};

std::string tick_text(double v, double step) {
    char buf[32];
    std::snprintf(buf, sizeof buf, step < 1.0 ? "%.1f" : "%.0f", v);
    return buf;
}

void draw_axes(Canvas& canvas, const Frame& f) {
    const int th = 7 * kTextScale;
    for (double v = f.x.lo; v <= f.x.hi + f.x.step * 0.5; v += f.x.step) {
        canvas.vline(f.px(v), f.top, f.bottom, kPlotGrid);
        const std::string s = tick_text(v, f.x.step);
        canvas.text(f.px(v) - text_width(s, kTextScale) / 2, f.bottom + 6, s, kText, kTextScale);
    }
    for (double v = f.y.lo; v <= f.y.hi + f.y.step * 0.5; v += f.y.step) {
        canvas.hline(f.left, f.right, f.py(v), kPlotGrid);
        const std::string s = tick_text(v, f.y.step);
        canvas.text(f.left - 8 - text_width(s, kTextScale), f.py(v) - th / 2, s, kText, kTextScale);
    }
    canvas.line(f.left, f.top, f.left, f.bottom, kPlotAxis);
    canvas.line(f.left, f.bottom, f.right, f.bottom, kPlotAxis);
}

void draw_points(Canvas& canvas, const Frame& f, const std::vector<CurvePoint>& points) {
    for (size_t i = 1; i < points.size(); ++i)
        canvas.line(f.px(points[i - 1].x), f.py(points[i - 1].y), f.px(points[i].x), f.py(points[i].y), kCurve);
    // Labels on a white box so the curve does not cross their letters; right of the point,
    // or left of it near the right edge. The markers go on top of everything.
    const int th = 7 * kTextScale;
    for (const CurvePoint& p : points) {
        const int x = f.px(p.x), y = f.py(p.y), w = text_width(p.label, kTextScale);
        const int lx = x + 8 + w < canvas.image.width - 4 ? x + 8 : x - 8 - w;
        canvas.fill(lx - 2, y - th - 4, lx + w, y - 2, kLabelBox);
        canvas.text(lx, y - th - 2, p.label, kText, kTextScale);
    }
    for (const CurvePoint& p : points) canvas.fill(f.px(p.x) - 3, f.py(p.y) - 3, f.px(p.x) + 3, f.py(p.y) + 3, kPoint);
}

}  // namespace

RgbaImage draw_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options) {
    if (points.empty()) throw std::invalid_argument("curve plot: no points");
    if (options.width < 200 || options.height < 150) throw std::invalid_argument("curve plot: image too small");
    double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
    for (const CurvePoint& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw std::invalid_argument("curve plot: " + p.label + ": coordinate is not finite");
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
    RgbaImage image = blank_plot_image(options.width, options.height);
    Canvas canvas{image};
    const Frame frame{110, 60, options.width - 40, options.height - 70, Axis::around(std::min(0.0, x0), x1),
                      Axis::around(y0, y1)};
    draw_axes(canvas, frame);
    draw_points(canvas, frame, points);
    canvas.text(8, 4, options.title, kText, kTextScale);
    canvas.text((frame.left + frame.right - text_width(options.x_label, kTextScale)) / 2, options.height - 30,
                options.x_label, kText, kTextScale);
    canvas.text(8, frame.top - 30, options.y_label, kText, kTextScale);
    return image;
}

void write_curve_plot(const std::filesystem::path& path, const std::vector<CurvePoint>& points,
                      const CurvePlotOptions& options) {
    write_png_atomically(path, draw_curve_plot(points, options));
}

}  // namespace parallax
