#include "runtime/lens_density_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "render/lens_density.hpp"

namespace parallax {
namespace {

constexpr PlotColor kText{20, 20, 20, 255};
constexpr PlotColor kNotShown{190, 190, 190, 255};
constexpr int kTextScale = 2;
constexpr int kMargin = 16;
constexpr int kBarWidth = 24;

// Viridis at five stops (perceptually ordered, readable in grey): 0 → dark, max → yellow.
PlotColor ramp(double t) {
    static constexpr std::array<std::array<double, 3>, 5> kStops{
        {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
    t = std::clamp(t, 0.0, 1.0) * 4.0;
    const int i = std::min(3, int(t));
    const double f = t - i;
    PlotColor c{0, 0, 0, 255};
    for (int k = 0; k < 3; ++k) c[size_t(k)] = uint8_t(std::lround(kStops[size_t(i)][size_t(k)] * (1 - f) + kStops[size_t(i) + 1][size_t(k)] * f));
    return c;
}

std::string format(double v, const char* spec) {
    char text[64];
    std::snprintf(text, sizeof text, spec, v);
    return text;
}

}  // namespace

LensDensityPlot draw_lens_density_plot(const HmdProfile& hmd, double render_scale, int eye_width) {
    const int eye_height = std::max(1, int(std::lround(eye_width * double(hmd.eye_resolution[1]) / hmd.eye_resolution[0])));
    const LensDensityMap maps[2] = {lens_density_map(hmd, 0, uint32_t(eye_width), uint32_t(eye_height), render_scale),
                                    lens_density_map(hmd, 1, uint32_t(eye_width), uint32_t(eye_height), render_scale)};
    const PlotTicks ticks = PlotTicks::around(0.0, std::max({maps[0].max, maps[1].max, 1e-6f}), 5);

    const int line = text_height(kTextScale) + 6;
    const int top = kMargin + 2 * line + 4;  // title and subtitle
    const std::string axis_label = "panel pixels per render pixel";
    const int bar_left = kMargin + 2 * eye_width + kMargin + 2 * kMargin;
    int tick_width = 0;
    for (double v : ticks.values()) tick_width = std::max(tick_width, text_width(ticks.label(v), kTextScale));
    const std::string title = "Lens density of " + hmd.name + " at render scale " + format(render_scale, "%.2f");
    const std::string subtitle = "k1 " + format(hmd.distortion.k1, "%.3g") + ", k2 " + format(hmd.distortion.k2, "%.3g") +
                                 ", green channel; each map spans the eye image's field of view";
    const std::string not_shown = "not shown by the panel (outside the lens or the panel)";
    // Wide enough for the maps and the bar, and for every line of text (none is clipped).
    const int width = std::max({bar_left + kBarWidth + 6 + tick_width + kMargin + line + kMargin,
                                2 * kMargin + text_width(title, kTextScale), 2 * kMargin + text_width(subtitle, 1),
                                2 * kMargin + eye_width + text_width(not_shown, 1) + 24});
    const int height = top + eye_height + line + 8 + line * 2 + kMargin;

    LensDensityPlot plot;
    plot.image = blank_plot_image(width, height);
    Canvas canvas{plot.image};
    const int title_w = canvas.text(kMargin, kMargin, title, kText, kTextScale);
    plot.title = {kMargin, kMargin, kMargin + title_w, kMargin + text_height(kTextScale)};
    canvas.text(kMargin, kMargin + line, subtitle, kText, 1);

    for (int eye = 0; eye < 2; ++eye) {
        const LensDensityMap& m = maps[eye];
        const int left = kMargin + eye * (eye_width + kMargin);
        plot.eyes[eye] = {left, top, left + eye_width - 1, top + eye_height - 1};
        for (int y = 0; y < eye_height; ++y)
            for (int x = 0; x < eye_width; ++x) {
                const float d = m.density[size_t(y) * size_t(eye_width) + size_t(x)];
                canvas.set(left + x, top + y, d > 0.0f ? ramp(ticks.t(d)) : kNotShown);
            }
        const std::string label = std::string(eye == 0 ? "left" : "right") + " eye: max " + format(m.max, "%.2f") +
                                  ", min shown " + format(m.min_shown, "%.2f");
        canvas.text(left, top + eye_height + 6, label, kText, 1);
    }

    // The colour bar: value rises upward, ticks on its right, the unit along it.
    const int bar_top = top, bar_bottom = top + eye_height - 1;
    plot.colour_bar = {bar_left, bar_top, bar_left + kBarWidth - 1, bar_bottom};
    for (int y = bar_top; y <= bar_bottom; ++y)
        canvas.hline(bar_left, bar_left + kBarWidth - 1, y, ramp(double(bar_bottom - y) / std::max(1, bar_bottom - bar_top)));
    for (double v : ticks.values()) {
        const int y = bar_bottom - int(std::lround(ticks.t(v) * (bar_bottom - bar_top)));
        canvas.hline(bar_left + kBarWidth, bar_left + kBarWidth + 4, y, kPlotAxis);
        canvas.text(bar_left + kBarWidth + 6, y - text_height(kTextScale) / 2, ticks.label(v), kText, kTextScale);
    }
    const int label_x = bar_left + kBarWidth + 6 + tick_width + kMargin;
    const int label_len = text_width(axis_label, 1);
    draw_text_vertical(canvas, label_x, bar_top + (eye_height + label_len) / 2, axis_label, kText, 1);

    draw_legend(canvas, kMargin + 2 * eye_width + kMargin, top + eye_height + line + 8,
                {{not_shown, kNotShown, LegendMark::box}}, 1);
    return plot;
}

void write_lens_density_plot(const std::filesystem::path& path, const HmdProfile& hmd, double render_scale) {
    write_png_atomically(path, draw_lens_density_plot(hmd, render_scale).image);
}

}  // namespace parallax
