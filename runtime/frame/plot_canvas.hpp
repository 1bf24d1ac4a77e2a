#pragma once
// The drawing the PNG plots share (frame-time plot, tradeoff curve): an RGBA8 image,
// exact integer lines, small bitmap text (stb_easy_font) and atomic PNG output.
#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace parallax {

struct RgbaImage {
    int width = 0;
    int height = 0;
    std::vector<uint8_t> pixels;  // RGBA8, row-major, top row first
};

using PlotColor = std::array<uint8_t, 4>;
inline constexpr uint8_t kPlotBackground[4] = {255, 255, 255, 255};
inline constexpr PlotColor kPlotAxis{60, 60, 60, 255};
inline constexpr PlotColor kPlotGrid{225, 225, 225, 255};

// A white image of the given size.
RgbaImage blank_plot_image(int width, int height);

struct Canvas {
    RgbaImage& image;

    void set(int x, int y, const PlotColor& c);
    // Bresenham: exact integer steps, no dependence on anti-aliasing state.
    void line(int x0, int y0, int x1, int y1, const PlotColor& c);
    void hline(int x0, int x1, int y, const PlotColor& c, int dash = 0);
    void vline(int x, int y0, int y1, const PlotColor& c, int dash = 0);
    void fill(int x0, int y0, int x1, int y1, const PlotColor& c);  // inclusive corners
    // ASCII text with its top-left corner at (x, y), `scale` pixels per font unit
    // (about 7 units a line); returns the width drawn.
    int text(int x, int y, const std::string& text, const PlotColor& c, int scale = 1);
};

// Width of `text` in pixels at `scale`, without drawing it.
int text_width(const std::string& text, int scale = 1);
// Height of one line of capitals and digits at `scale` (stb_easy_font's glyphs are 7 units).
inline int text_height(int scale = 1) { return 7 * scale; }

// Text rotated a quarter turn counter-clockwise (reads bottom to top, as a y-axis label):
// (x, y) is where the text starts, its baseline side facing right. Returns the length drawn.
int draw_text_vertical(Canvas& canvas, int x, int y, const std::string& text, const PlotColor& c,
                       int scale = 1);

// Axis ticks on a 1-2-5 step: [lo, hi] widened to whole steps, about `target` of them.
struct PlotTicks {
    double lo = 0.0, hi = 1.0, step = 1.0;
    static PlotTicks around(double lo, double hi, int target = 5);
    double t(double v) const { return (v - lo) / (hi - lo); }
    std::vector<double> values() const;
    // The tick's number with as many decimals as the step needs ("0.25", "5", "150").
    std::string label(double v) const;
};

struct PlotRect {
    int left = 0, top = 0, right = 0, bottom = 0;  // inclusive
};

// How a legend entry shows its series: a line, a dashed line, a short vertical tick
// (events) or a filled box.
enum class LegendMark { line, dashed, tick, box };
struct LegendEntry {
    std::string label;
    PlotColor color;
    LegendMark mark = LegendMark::line;
};
// A boxed legend, one entry per row, its top-right corner at (right, top). Returns the box.
PlotRect draw_legend(Canvas& canvas, int right, int top, const std::vector<LegendEntry>& entries,
                     int scale = 1);

// Pixels inside `r` that differ from the background (tests: "is the title drawn?").
size_t inked_pixels(const RgbaImage& image, const PlotRect& r);

// Encodes the image as PNG and writes it atomically.
void write_png_atomically(const std::filesystem::path& path, const RgbaImage& image);

}  // namespace parallax
