#pragma once
// The drawing the PNG plots share (frame-time plot, tradeoff curve): an RGBA8 image,
// exact integer lines, small bitmap text (stb_easy_font) and atomic PNG output.
#include <array>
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

// Encodes the image as PNG and writes it atomically.
void write_png_atomically(const std::filesystem::path& path, const RgbaImage& image);

}  // namespace parallax
