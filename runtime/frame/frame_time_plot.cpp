#include "runtime/frame/frame_time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace parallax {
namespace {

// One colour per meaning.
constexpr PlotColor kFrameTime{30, 90, 200, 255};
constexpr PlotColor kRefresh{210, 40, 40, 255};
constexpr PlotColor kBudget{240, 150, 20, 255};
constexpr PlotColor kScale{40, 160, 60, 255};
constexpr PlotColor kMiss{140, 40, 170, 255};
constexpr PlotColor kShown{90, 90, 90, 255};
constexpr PlotColor kDivisor{0, 150, 170, 255};
constexpr PlotColor kMarker{20, 20, 20, 255};
constexpr PlotColor kText{20, 20, 20, 255};
constexpr int kText2 = 2;  // every label at 2 px per font unit: 14 px capitals
constexpr int kLeft = 100, kLegendWidth = 320, kMissStrip = 14;

int text_h() { return text_height(kText2); }

std::string format_ms(double ms) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f ms", ms);
    return buf;
}

// A panel: its plot area and its value axis; frames map onto the shared x range.
struct Panel {
    PlotRect area;
    PlotTicks y;
    double frames;

    int x(double frame) const {
        const double t = frames > 1 ? frame / (frames - 1) : 0.0;
        return area.left + static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * (area.right - area.left)));
    }
    int py(double v) const {
        const double t = std::clamp(y.t(v), 0.0, 1.0);
        return area.bottom - static_cast<int>(std::lround(t * (area.bottom - area.top)));
    }
};

void draw_value_axis(Canvas& canvas, const Panel& p, const PlotTicks& x_ticks, const std::string& label) {
    for (double v : x_ticks.values()) canvas.vline(p.x(v), p.area.top, p.area.bottom, kPlotGrid);
    for (double v : p.y.values()) {
        canvas.hline(p.area.left, p.area.right, p.py(v), kPlotGrid);
        const std::string s = p.y.label(v);
        canvas.text(p.area.left - 6 - text_width(s, kText2), p.py(v) - text_h() / 2, s, kText, kText2);
    }
    // The axis name, reading upwards, centred on the panel, left of the tick values.
    const int length = text_width(label, kText2);
    draw_text_vertical(canvas, 6, (p.area.top + p.area.bottom + length) / 2, label, kText, kText2);
    canvas.line(p.area.left, p.area.top, p.area.left, p.area.bottom, kPlotAxis);
    canvas.line(p.area.left, p.area.bottom, p.area.right, p.area.bottom, kPlotAxis);
}

template <typename Value>
void draw_series(Canvas& canvas, const Panel& p, const std::vector<FrameRecord>& frames, const PlotColor& c,
                 Value value, bool steps = false) {
    for (size_t i = 0; i < frames.size(); ++i) {
        const int x = p.x(static_cast<double>(i)), y = p.py(value(i));
        if (i == 0) {
            canvas.set(x, y, c);
            continue;
        }
        const int px = p.x(static_cast<double>(i - 1)), py = p.py(value(i - 1));
        if (steps) {
            canvas.line(px, py, x, py, c);
            canvas.line(x, py, x, y, c);
        } else {
            canvas.line(px, py, x, y, c);
        }
    }
}

// Refreshes frame i was on the panel: until the next frame latched; the last frame is
// counted as its divisor.
double refreshes_shown(const std::vector<FrameRecord>& frames, size_t i, double period_ns) {
    if (i + 1 >= frames.size() || period_ns <= 0) return frames[i].divisor;
    return std::round(static_cast<double>(frames[i + 1].vsync_ns - frames[i].vsync_ns) / period_ns);
}

}  // namespace

FrameTimePlotLayout frame_time_plot_layout(const FrameTimePlotOptions& o) {
    FrameTimePlotLayout layout;
    const int header = o.subtitle.empty() ? 40 : 62;
    layout.title = {8, 6, o.width - 8, 6 + text_h() + 2};
    const int right = o.width - kLegendWidth;
    const int bottom = o.height - 50;  // x tick values and the axis name below
    const int gap = 16 + kMissStrip;
    const int small = std::max(60, (bottom - header) / 6);
    const int below = (o.scale_panel ? small + gap : 0) + (o.cadence_panel ? small + gap : 0);
    layout.frame_time = {kLeft, header + 8, right, bottom - below};
    int top = layout.frame_time.bottom + gap;
    if (o.scale_panel) {
        layout.scale = {kLeft, top, right, top + small};
        top += small + gap;
    }
    if (o.cadence_panel) layout.cadence = {kLeft, top, right, top + small};
    layout.x_axis_label = {kLeft, o.height - 6 - text_h(), right, o.height - 4};
    return layout;
}

RgbaImage draw_frame_time_plot(const std::vector<FrameRecord>& frames, const FrameTimePlotOptions& options) {
    if (options.width < 480 || options.height < 360) {
        throw std::invalid_argument("frame-time plot: image must be at least 480x360");
    }
    const FrameTimePlotLayout layout = frame_time_plot_layout(options);
    RgbaImage image = blank_plot_image(options.width, options.height);
    Canvas canvas{image};
    const double n = static_cast<double>(std::max<size_t>(frames.size(), 1));
    const PlotTicks x_ticks = PlotTicks::around(0.0, std::max(n - 1, 1.0), 10);

    // Room for twice the refresh period and for the slowest frame short of the worst 2%: a
    // few enormous stalls should not flatten every other frame onto the axis, but a run whose
    // every frame is slow (lavapipe at native size) must still show its curve.
    std::vector<double> times;
    for (const FrameRecord& f : frames) times.push_back(std::isfinite(f.frame_ms) ? f.frame_ms : 0.0);
    std::sort(times.begin(), times.end());
    const double typical_slow = times.empty() ? 0.0 : times[static_cast<size_t>(0.98 * double(times.size() - 1))];
    const double reference = std::max({options.refresh_period_ms, options.budget_ms, 1.0});
    const Panel ms{layout.frame_time, PlotTicks::around(0.0, std::max(2.0 * reference, 1.1 * typical_slow), 6), n};
    draw_value_axis(canvas, ms, x_ticks, "frame time (ms)");
    if (options.budget_ms > 0) canvas.hline(ms.area.left, ms.area.right, ms.py(options.budget_ms), kBudget, 6);
    if (options.refresh_period_ms > 0)
        canvas.hline(ms.area.left, ms.area.right, ms.py(options.refresh_period_ms), kRefresh, 6);
    draw_series(canvas, ms, frames, kFrameTime, [&](size_t i) { return frames[i].frame_ms; });
    bool any_miss = false;
    for (size_t i = 0; i < frames.size(); ++i) {
        if (!frames[i].missed) continue;
        any_miss = true;
        const int x = ms.x(static_cast<double>(i));
        canvas.line(x, ms.area.bottom + 3, x, ms.area.bottom + kMissStrip, kMiss);
    }
    std::vector<LegendEntry> legend{{"frame time", kFrameTime, LegendMark::line}};
    if (options.refresh_period_ms > 0)
        legend.push_back({"refresh period " + format_ms(options.refresh_period_ms), kRefresh, LegendMark::dashed});
    if (options.budget_ms > 0)
        legend.push_back({"budget " + format_ms(options.budget_ms), kBudget, LegendMark::dashed});
    legend.push_back({any_miss ? "missed frame" : "missed: none", kMiss, LegendMark::tick});
    draw_legend(canvas, options.width - 8, ms.area.top, legend, kText2);

    std::vector<const Panel*> panels{&ms};
    const Panel scale{layout.scale, PlotTicks::around(0.0, 1.0, 5), n};
    if (options.scale_panel) {
        draw_value_axis(canvas, scale, x_ticks, "res. scale");
        draw_series(canvas, scale, frames, kScale, [&](size_t i) { return frames[i].resolution_scale; }, true);
        draw_legend(canvas, options.width - 8, scale.area.top,
                    {{"resolution scale", kScale, LegendMark::line}}, kText2);
        panels.push_back(&scale);
    }
    Panel cadence{layout.cadence, {}, n};
    if (options.cadence_panel) {
        const double period_ns = options.refresh_period_ms * 1e6;
        double most = 4.0;
        for (size_t i = 0; i < frames.size(); ++i) most = std::max(most, refreshes_shown(frames, i, period_ns));
        cadence.y = {0.0, std::min(most, 12.0), most > 8 ? 2.0 : 1.0};
        draw_value_axis(canvas, cadence, x_ticks, "refreshes");
        draw_series(canvas, cadence, frames, kDivisor, [&](size_t i) { return double(frames[i].divisor); }, true);
        draw_series(canvas, cadence, frames, kShown, [&](size_t i) { return refreshes_shown(frames, i, period_ns); },
                    true);
        draw_legend(canvas, options.width - 8, cadence.area.top,
                    {{"refreshes shown", kShown, LegendMark::line},
                     {"divisor lock", kDivisor, LegendMark::line}},
                    kText2);
        panels.push_back(&cadence);
    }

    // Frame ticks under the last panel, the axis name under them.
    const Panel& last = *panels.back();
    // A tick past the last frame (the 1-2-5 steps round the range up) or one whose label
    // would touch its neighbour's is left unlabelled, so no label covers another.
    int previous_right = std::numeric_limits<int>::min();
    for (double v : x_ticks.values()) {
        if (v > n) continue;
        const std::string s = x_ticks.label(v);
        const int left = last.x(v) - text_width(s, kText2) / 2;
        if (left < previous_right + text_width(" ", kText2)) continue;
        canvas.text(left, last.area.bottom + 6, s, kText, kText2);
        previous_right = left + text_width(s, kText2);
    }
    const std::string x_label = "frame (index in the run)";
    canvas.text((layout.x_axis_label.left + layout.x_axis_label.right - text_width(x_label, kText2)) / 2,
                layout.x_axis_label.top, x_label, kText, kText2);

    for (const PlotMarker& m : options.markers) {
        const int x = ms.x(m.frame - 0.5);
        for (const Panel* p : panels) canvas.vline(x, p->area.top, p->area.bottom, kMarker, 4);
        const int w = text_width(m.label, kText2);
        const int lx = x + 6 + w < ms.area.right ? x + 6 : x - 6 - w;
        canvas.fill(lx - 2, ms.area.top + 2, lx + w + 2, ms.area.top + 6 + text_h(), {255, 255, 255, 255});
        canvas.text(lx, ms.area.top + 4, m.label, kMarker, kText2);
    }

    canvas.text(layout.title.left, layout.title.top, options.title, kText, kText2);
    if (!options.subtitle.empty()) canvas.text(layout.title.left, layout.title.bottom + 8, options.subtitle, kText, kText2);
    return image;
}

void write_frame_time_plot(const std::filesystem::path& path, const std::vector<FrameRecord>& frames,
                           const FrameTimePlotOptions& options) {
    write_png_atomically(path, draw_frame_time_plot(frames, options));
}

}  // namespace parallax
