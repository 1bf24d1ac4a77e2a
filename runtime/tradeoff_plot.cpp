#include "runtime/tradeoff_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

namespace parallax {
namespace {

// Fifteen distinct colours: the shafts ladder has fourteen series (M × size, two patterns).
constexpr PlotColor kCurves[] = {{30, 90, 200, 255},  {20, 150, 60, 255},  {200, 120, 20, 255}, {140, 40, 170, 255},
                                 {0, 160, 170, 255},  {220, 50, 120, 255}, {110, 110, 110, 255}, {150, 130, 0, 255},
                                 {120, 60, 20, 255},  {0, 0, 0, 255},      {90, 180, 255, 255}, {130, 200, 40, 255},
                                 {255, 150, 150, 255}, {40, 40, 120, 255}, {0, 100, 90, 255}};
constexpr PlotColor kPoint{210, 40, 40, 255};
constexpr PlotColor kText{20, 20, 20, 255};
constexpr int kTextScale = 2;
constexpr int kMarkerHalf = 3;
// Glyph box at kTextScale: capitals and digits are 7 units, descenders add 2.
constexpr int kLineHeight = 9 * kTextScale;

bool overlaps(const PlotRect& a, const PlotRect& b) {
    return a.left <= b.right && b.left <= a.right && a.top <= b.bottom && b.top <= a.bottom;
}

bool inside(const PlotRect& r, const PlotRect& frame) {
    return r.left >= frame.left && r.right <= frame.right && r.top >= frame.top && r.bottom <= frame.bottom;
}

// Ticks 1, 2, 5 per decade from the decade at or below lo to the step at or above hi.
struct LogTicks {
    double lo = 1.0, hi = 10.0;
    static LogTicks around(double lo, double hi) {
        const double steps[] = {1.0, 2.0, 5.0, 10.0};
        double decade = std::pow(10.0, std::floor(std::log10(lo)));
        LogTicks t{decade, decade};
        for (double s : steps)
            if (s * decade <= lo) t.lo = s * decade;
        decade = std::pow(10.0, std::floor(std::log10(hi)));
        for (double s : steps)
            if (t.hi = s * decade; t.hi >= hi) break;
        if (t.hi <= t.lo) t.hi = t.lo * 2.0;
        return t;
    }
    double t(double v) const { return std::log(v / lo) / std::log(hi / lo); }
    std::vector<double> values() const {
        std::vector<double> v;
        for (double decade = std::pow(10.0, std::floor(std::log10(lo))); decade <= hi; decade *= 10.0)
            for (double s : {1.0, 2.0, 5.0})
                if (s * decade >= lo * (1 - 1e-9) && s * decade <= hi * (1 + 1e-9)) v.push_back(s * decade);
        return v;
    }
    std::string label(double v) const {
        char buf[32];
        std::snprintf(buf, sizeof buf, "%g", v);
        return buf;
    }
};

struct Frame {
    PlotRect r;
    PlotTicks x, y;
    std::optional<LogTicks> log_x;  // set: x is logarithmic and `x` unused
    double tx(double v) const { return log_x ? log_x->t(v) : x.t(v); }
    std::vector<double> x_values() const { return log_x ? log_x->values() : x.values(); }
    std::string x_label(double v) const { return log_x ? log_x->label(v) : x.label(v); }
    int px(double v) const { return r.left + static_cast<int>(std::lround(tx(v) * (r.right - r.left))); }
    int py(double v) const { return r.bottom - static_cast<int>(std::lround(y.t(v) * (r.bottom - r.top))); }
};

std::string point_number(size_t i) { return std::to_string(i + 1); }

std::vector<std::string> series_names(const std::vector<CurvePoint>& points);
PlotColor series_color(const std::vector<std::string>& names, const std::string& series);

// One line per series ("ladder order" for the single unnamed curve), then number: setting.
std::vector<LegendEntry> legend_entries(const std::vector<CurvePoint>& points) {
    const std::vector<std::string> names = series_names(points);
    std::vector<LegendEntry> entries;
    for (const std::string& n : names)
        entries.push_back({n.empty() ? "ladder order" : n, series_color(names, n), LegendMark::line});
    for (size_t i = 0; i < points.size(); ++i)
        entries.push_back({point_number(i) + ": " + points[i].label, kPoint, LegendMark::box});
    return entries;
}

// The legend's size, measured by drawing it on a scratch image (draw_legend owns its metrics).
PlotRect legend_size(const std::vector<LegendEntry>& entries) {
    RgbaImage scratch = blank_plot_image(1, 1);
    Canvas canvas{scratch};
    return draw_legend(canvas, 0, 0, entries, kTextScale);
}

// A box for a point's number: the first spot, in rings of growing distance around the
// marker, that stays inside the plot frame and touches no marker and no number placed
// before it. Crowded points thereby get their numbers pushed outward instead of stacked.
PlotRect place_number(int x, int y, int w, const PlotRect& frame, const std::vector<PlotRect>& taken) {
    const int h = kLineHeight;
    PlotRect first{};
    bool have_first = false;
    for (int ring = 0; ring < 12; ++ring) {
        const int d = kMarkerHalf + 3 + ring * (h / 2);
        const PlotRect candidates[] = {
            {x + d, y - d - h, x + d + w, y - d},      // above right
            {x + d, y + d, x + d + w, y + d + h},      // below right
            {x - d - w, y - d - h, x - d, y - d},      // above left
            {x - d - w, y + d, x - d, y + d + h},      // below left
            {x + d, y - h / 2, x + d + w, y + h / 2},  // right
            {x - d - w, y - h / 2, x - d, y + h / 2},  // left
            {x - w / 2, y - d - h, x + w / 2, y - d},  // above
            {x - w / 2, y + d, x + w / 2, y + d + h},  // below
        };
        for (const PlotRect& c : candidates) {
            if (!inside(c, frame)) continue;
            if (!have_first) first = c, have_first = true;
            if (std::none_of(taken.begin(), taken.end(), [&](const PlotRect& t) { return overlaps(c, t); })) return c;
        }
    }
    return have_first ? first : PlotRect{x + 6, y - h, x + 6 + w, y};
}

Frame plot_frame(const std::vector<CurvePoint>& points, const PlotRect& r, bool log_x) {
    double x0 = points[0].x, x1 = x0, y0 = points[0].y, y1 = y0;
    for (const CurvePoint& p : points)
        x0 = std::min(x0, p.x), x1 = std::max(x1, p.x), y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    // Cost from 0, so that ratios between settings read off the axis (on a log axis they
    // are distances); error padded to whole ticks.
    Frame f{r, PlotTicks::around(0.0, x1 * 1.04, 6), PlotTicks::around(y0, y1, 5), std::nullopt};
    if (log_x) f.log_x = LogTicks::around(x0, x1);
    return f;
}

void check_points(const std::vector<CurvePoint>& points, const CurvePlotOptions& options) {
    if (points.empty()) throw std::invalid_argument("curve plot: no points");
    if (options.width < 400 || options.height < 200) throw std::invalid_argument("curve plot: image too small");
    for (const CurvePoint& p : points) {
        if (!std::isfinite(p.x) || !std::isfinite(p.y))
            throw std::invalid_argument("curve plot: " + p.label + ": coordinate is not finite");
        if (options.log_x && !(p.x > 0.0))
            throw std::invalid_argument("curve plot: " + p.label + ": cost is not positive on a log axis");
    }
}

void draw_axes(Canvas& canvas, const Frame& f) {
    for (double v : f.x_values()) {
        canvas.vline(f.px(v), f.r.top, f.r.bottom, kPlotGrid);
        canvas.vline(f.px(v), f.r.bottom, f.r.bottom + 4, kPlotAxis);
        const std::string s = f.x_label(v);
        canvas.text(f.px(v) - text_width(s, kTextScale) / 2, f.r.bottom + 8, s, kText, kTextScale);
    }
    for (double v : f.y.values()) {
        canvas.hline(f.r.left, f.r.right, f.py(v), kPlotGrid);
        canvas.hline(f.r.left - 4, f.r.left, f.py(v), kPlotAxis);
        const std::string s = f.y.label(v);
        canvas.text(f.r.left - 8 - text_width(s, kTextScale), f.py(v) - text_height(kTextScale) / 2, s, kText,
                    kTextScale);
    }
    canvas.line(f.r.left, f.r.top, f.r.left, f.r.bottom, kPlotAxis);
    canvas.line(f.r.left, f.r.bottom, f.r.right, f.r.bottom, kPlotAxis);
}

std::vector<std::string> series_names(const std::vector<CurvePoint>& points) {
    std::vector<std::string> names;
    for (const CurvePoint& p : points)
        if (std::find(names.begin(), names.end(), p.series) == names.end()) names.push_back(p.series);
    return names;
}

PlotColor series_color(const std::vector<std::string>& names, const std::string& series) {
    const auto i = size_t(std::find(names.begin(), names.end(), series) - names.begin());
    return kCurves[i % (sizeof kCurves / sizeof kCurves[0])];
}

// Each series joined in ladder order, in its own colour.
void draw_curves(Canvas& canvas, const Frame& f, const std::vector<CurvePoint>& points) {
    const std::vector<std::string> names = series_names(points);
    for (const std::string& series : names) {
        const CurvePoint* last = nullptr;
        for (const CurvePoint& p : points) {
            if (p.series != series) continue;
            if (last) canvas.line(f.px(last->x), f.py(last->y), f.px(p.x), f.py(p.y), series_color(names, series));
            last = &p;
        }
    }
}

}  // namespace

CurvePlotLayout layout_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options) {
    check_points(points, options);
    CurvePlotLayout l;
    // The legend has its own column right of the axes, so it never covers a point; the
    // image grows downward where a long ladder's legend would not fit.
    const PlotRect legend = legend_size(legend_entries(points));
    const int legend_w = legend.right - legend.left;
    const int w = options.width, h = std::max(options.height, 40 + (legend.bottom - legend.top) + 10);
    l.width = w;
    l.height = h;
    l.title = {8, 6, 8 + text_width(options.title, kTextScale), 6 + kLineHeight};
    l.legend = {w - 10 - legend_w, 40, w - 10, 40 + (legend.bottom - legend.top)};
    l.plot = {100, 40, l.legend.left - 30, h - 70};
    const int xl = text_width(options.x_label, kTextScale);
    l.x_label = {(l.plot.left + l.plot.right - xl) / 2, h - 30, (l.plot.left + l.plot.right + xl) / 2, h - 30 + kLineHeight};
    const int yl = text_width(options.y_label, kTextScale);
    const int y_mid = (l.plot.top + l.plot.bottom) / 2;
    l.y_label = {10, y_mid - yl / 2, 10 + kLineHeight, y_mid + yl / 2};
    const Frame f = plot_frame(points, l.plot, options.log_x);
    for (const CurvePoint& p : points) {
        const int x = f.px(p.x), y = f.py(p.y);
        l.markers.push_back({x - kMarkerHalf, y - kMarkerHalf, x + kMarkerHalf, y + kMarkerHalf});
    }
    std::vector<PlotRect> taken = l.markers;
    for (size_t i = 0; i < points.size(); ++i) {
        const int x = (l.markers[i].left + l.markers[i].right) / 2, y = (l.markers[i].top + l.markers[i].bottom) / 2;
        l.numbers.push_back(place_number(x, y, text_width(point_number(i), kTextScale) + 2, l.plot, taken));
        taken.push_back(l.numbers.back());
    }
    return l;
}

RgbaImage draw_curve_plot(const std::vector<CurvePoint>& points, const CurvePlotOptions& options) {
    const CurvePlotLayout l = layout_curve_plot(points, options);
    RgbaImage image = blank_plot_image(l.width, l.height);
    Canvas canvas{image};
    const Frame f = plot_frame(points, l.plot, options.log_x);
    draw_axes(canvas, f);
    draw_curves(canvas, f, points);
    for (const PlotRect& m : l.markers) canvas.fill(m.left, m.top, m.right, m.bottom, kPoint);
    for (size_t i = 0; i < points.size(); ++i) {
        const PlotRect& n = l.numbers[i];
        canvas.fill(n.left, n.top, n.right, n.bottom, {255, 255, 255, 255});  // the curve must not cross digits
        canvas.text(n.left + 1, n.top + 2, point_number(i), kText, kTextScale);
    }
    draw_legend(canvas, l.legend.right, l.legend.top, legend_entries(points), kTextScale);
    canvas.text(l.title.left, l.title.top, options.title, kText, kTextScale);
    canvas.text(l.x_label.left, l.x_label.top, options.x_label, kText, kTextScale);
    draw_text_vertical(canvas, l.y_label.left, l.y_label.bottom, options.y_label, kText, kTextScale);
    return image;
}

void write_curve_plot(const std::filesystem::path& path, const std::vector<CurvePoint>& points,
                      const CurvePlotOptions& options) {
    write_png_atomically(path, draw_curve_plot(points, options));
}

}  // namespace parallax
