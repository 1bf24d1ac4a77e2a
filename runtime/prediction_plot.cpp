#include "runtime/prediction_plot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parallax {
namespace {

constexpr int kWidth = 1400, kHeight = 640;
constexpr int kTextScale = 2;
constexpr int kLineHeight = 9 * kTextScale;
constexpr int kMarkerHalf = 3;
constexpr PlotColor kText{20, 20, 20, 255};
// Distinct on white and to most colour-blind readers (Okabe & Ito 2008), then grey shades.
constexpr PlotColor kPalette[] = {{0, 0, 0, 255},       {230, 159, 0, 255},   {86, 180, 233, 255},
                                  {0, 158, 115, 255},   {213, 94, 0, 255},    {0, 114, 178, 255},
                                  {204, 121, 167, 255}, {150, 150, 40, 255},  {120, 120, 120, 255}};

struct Series {
    std::string model;
    std::vector<double> h, p50, p99;
};

std::vector<Series> by_model(const std::vector<PredictionResult>& results) {
    std::vector<Series> out;
    for (const PredictionResult& r : results) {
        auto it = std::find_if(out.begin(), out.end(), [&](const Series& s) { return s.model == r.model; });
        if (it == out.end()) it = out.insert(out.end(), Series{r.model, {}, {}, {}});
        it->h.push_back(r.horizon_ms);
        it->p50.push_back(r.angular_deg.p50);
        it->p99.push_back(r.angular_deg.p99);
    }
    return out;
}

PlotColor color_of(size_t i) { return kPalette[i % (sizeof kPalette / sizeof kPalette[0])]; }

std::vector<LegendEntry> legend_entries(const std::vector<Series>& series) {
    std::vector<LegendEntry> e;
    for (size_t i = 0; i < series.size(); ++i) e.push_back({series[i].model, color_of(i), LegendMark::line});
    return e;
}

const char* kPanelNames[2] = {"median (p50)", "99th percentile (p99)"};
const std::vector<double>& panel_values(const Series& s, int panel) { return panel == 0 ? s.p50 : s.p99; }

struct Frame {
    PlotRect r;
    PlotTicks x, y;
    int px(double v) const { return r.left + static_cast<int>(std::lround(x.t(v) * (r.right - r.left))); }
    int py(double v) const { return r.bottom - static_cast<int>(std::lround(y.t(v) * (r.bottom - r.top))); }
};

// Each panel's own y range (the medians would be a flat line on the p99's scale).
Frame plot_frame(const std::vector<Series>& series, const PlotRect& r, int panel) {
    double hmax = 0.0, emax = 0.0;
    for (const Series& s : series) {
        for (double h : s.h) hmax = std::max(hmax, h);
        for (double e : panel_values(s, panel)) emax = std::max(emax, e);
    }
    return {r, PlotTicks::around(0.0, std::max(hmax, 1.0), 6), PlotTicks::around(0.0, std::max(emax, 1e-3), 6)};
}

std::vector<Series> checked_series(const std::vector<PredictionResult>& results) {
    if (results.empty()) throw std::invalid_argument("prediction plot: no results");
    for (const PredictionResult& r : results)
        if (!std::isfinite(r.angular_deg.p50) || !std::isfinite(r.angular_deg.p99) || !std::isfinite(r.horizon_ms))
            throw std::invalid_argument("prediction plot: " + r.model + ": error is not finite");
    return by_model(results);
}

// A two-pixel-wide line: the curves must stay readable where they cross the grid.
void thick_line(Canvas& c, int x0, int y0, int x1, int y1, const PlotColor& color) {
    c.line(x0, y0, x1, y1, color);
    c.line(x0, y0 + 1, x1, y1 + 1, color);
}

}  // namespace

PredictionPlotLayout layout_prediction_plot(const std::vector<PredictionResult>& results, const std::string& title) {
    const std::vector<Series> series = checked_series(results);
    PredictionPlotLayout l;
    l.title = {8, 6, 8 + text_width(title, kTextScale), 6 + kLineHeight};
    RgbaImage scratch = blank_plot_image(1, 1);
    Canvas scratch_canvas{scratch};
    const PlotRect legend = draw_legend(scratch_canvas, 0, 0, legend_entries(series), kTextScale);
    l.legend = {kWidth - 10 - (legend.right - legend.left), 60, kWidth - 10, 60 + (legend.bottom - legend.top)};
    // Two panels side by side, each with its own y ticks left of it.
    const int gap = 150, left = 110, right = l.legend.left - 30;
    const int panel_w = (right - left - gap) / 2;
    l.plots[0] = {left, 60, left + panel_w, kHeight - 70};
    l.plots[1] = {left + panel_w + gap, 60, right, kHeight - 70};
    const std::string xl = "prediction horizon (ms)", yl = "angular error (deg)";
    const int xw = text_width(xl, kTextScale), yw = text_width(yl, kTextScale);
    for (int k = 0; k < 2; ++k) {
        const PlotRect& p = l.plots[k];
        const int sw = text_width(kPanelNames[k], kTextScale);
        l.panel_titles[k] = {(p.left + p.right - sw) / 2, p.top - 8 - kLineHeight, (p.left + p.right + sw) / 2, p.top - 8};
        l.x_labels[k] = {(p.left + p.right - xw) / 2, kHeight - 30, (p.left + p.right + xw) / 2, kHeight - 30 + kLineHeight};
        const Frame f = plot_frame(series, p, k);
        // The axis label sits just left of the widest tick label, clear of the panel before.
        int widest = 0;
        for (double v : f.y.values()) widest = std::max(widest, text_width(f.y.label(v), kTextScale));
        const int y_mid = (p.top + p.bottom) / 2, x = p.left - 8 - widest - 14 - kLineHeight;
        l.y_labels[k] = {x, y_mid - yw / 2, x + kLineHeight, y_mid + yw / 2};
        for (double v : f.x.values()) {
            const int w = text_width(f.x.label(v), kTextScale);
            l.tick_labels.push_back({f.px(v) - w / 2, f.r.bottom + 8, f.px(v) - w / 2 + w, f.r.bottom + 8 + kLineHeight});
        }
        for (double v : f.y.values()) {
            const int w = text_width(f.y.label(v), kTextScale), y = f.py(v) - text_height(kTextScale) / 2;
            l.tick_labels.push_back({f.r.left - 8 - w, y, f.r.left - 8, y + text_height(kTextScale)});
        }
    }
    return l;
}

RgbaImage draw_prediction_plot(const std::vector<PredictionResult>& results, const std::string& title) {
    const PredictionPlotLayout l = layout_prediction_plot(results, title);
    const std::vector<Series> series = by_model(results);
    RgbaImage image = blank_plot_image(kWidth, kHeight);
    Canvas c{image};
    size_t tick = 0;
    for (int k = 0; k < 2; ++k) {
        const Frame f = plot_frame(series, l.plots[k], k);
        for (double v : f.x.values()) {
            c.vline(f.px(v), f.r.top, f.r.bottom, kPlotGrid);
            c.vline(f.px(v), f.r.bottom, f.r.bottom + 4, kPlotAxis);
            c.text(l.tick_labels[tick].left, l.tick_labels[tick].top, f.x.label(v), kText, kTextScale);
            ++tick;
        }
        for (double v : f.y.values()) {
            c.hline(f.r.left, f.r.right, f.py(v), kPlotGrid);
            c.hline(f.r.left - 4, f.r.left, f.py(v), kPlotAxis);
            c.text(l.tick_labels[tick].left, l.tick_labels[tick].top, f.y.label(v), kText, kTextScale);
            ++tick;
        }
        c.line(f.r.left, f.r.top, f.r.left, f.r.bottom, kPlotAxis);
        c.line(f.r.left, f.r.bottom, f.r.right, f.r.bottom, kPlotAxis);
        for (size_t i = 0; i < series.size(); ++i) {
            const Series& s = series[i];
            const std::vector<double>& e = panel_values(s, k);
            const PlotColor col = color_of(i);
            for (size_t j = 0; j + 1 < s.h.size(); ++j)
                thick_line(c, f.px(s.h[j]), f.py(e[j]), f.px(s.h[j + 1]), f.py(e[j + 1]), col);
            for (size_t j = 0; j < s.h.size(); ++j) {
                const int x = f.px(s.h[j]), y = f.py(e[j]);
                c.fill(x - kMarkerHalf, y - kMarkerHalf, x + kMarkerHalf, y + kMarkerHalf, col);
            }
        }
        c.text(l.panel_titles[k].left, l.panel_titles[k].top, kPanelNames[k], kText, kTextScale);
        c.text(l.x_labels[k].left, l.x_labels[k].top, "prediction horizon (ms)", kText, kTextScale);
        draw_text_vertical(c, l.y_labels[k].left, l.y_labels[k].bottom, "angular error (deg)", kText, kTextScale);
    }
    draw_legend(c, l.legend.right, l.legend.top, legend_entries(series), kTextScale);
    c.text(l.title.left, l.title.top, title, kText, kTextScale);
    return image;
}

void write_prediction_plot(const std::filesystem::path& path, const std::vector<PredictionResult>& results,
                           const std::string& title) {
    write_png_atomically(path, draw_prediction_plot(results, title));
}

}  // namespace parallax
