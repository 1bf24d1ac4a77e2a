#include "runtime/frame/plot_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

// Debian's libstb.so carries stb_image_write; only the declarations are needed here.
#include <stb_image_write.h>
// stb_easy_font is header-only and defines static helpers this file does not all call.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wsign-compare"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#include <stb_easy_font.h>
#pragma GCC diagnostic pop

#include "runtime/atomic_file.hpp"

namespace parallax {
namespace {

void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data), static_cast<size_t>(size));
}

// stb_easy_font's vertex: x, y, z, then an RGBA8 colour; four per quad.
struct FontVertex {
    float x, y, z;
    uint8_t color[4];
};

std::vector<FontVertex> text_quads(const std::string& text) {
    std::vector<FontVertex> quads(text.size() * 64 + 4);  // ~ the header's 270 bytes/char
    std::string copy = text;  // the API takes a mutable char*
    uint8_t color[4] = {0, 0, 0, 255};
    const int count = stb_easy_font_print(0, 0, copy.data(), color, quads.data(),
                                          static_cast<int>(quads.size() * sizeof(FontVertex)));
    quads.resize(static_cast<size_t>(count) * 4);
    return quads;
}

}  // namespace

RgbaImage blank_plot_image(int width, int height) {
    RgbaImage image;
    image.width = width;
    image.height = height;
    image.pixels.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 4);
    for (size_t i = 0; i < image.pixels.size(); i += 4)
        std::copy(std::begin(kPlotBackground), std::end(kPlotBackground),
                  image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    return image;
}

void Canvas::set(int x, int y, const PlotColor& c) {
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4;
    std::copy(c.begin(), c.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
}

void Canvas::line(int x0, int y0, int x1, int y1, const PlotColor& c) {
    const int dx = std::abs(x1 - x0), sx = x0 < x1 ? 1 : -1;
    const int dy = -std::abs(y1 - y0), sy = y0 < y1 ? 1 : -1;
    int error = dx + dy;
    for (;;) {
        set(x0, y0, c);
        if (x0 == x1 && y0 == y1) return;
        const int e2 = 2 * error;
        if (e2 >= dy) { error += dy; x0 += sx; }
        if (e2 <= dx) { error += dx; y0 += sy; }
    }
}

void Canvas::hline(int x0, int x1, int y, const PlotColor& c, int dash) {
    for (int x = x0; x <= x1; ++x)
        if (dash == 0 || (x / dash) % 2 == 0) set(x, y, c);
}

void Canvas::vline(int x, int y0, int y1, const PlotColor& c, int dash) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y)
        if (dash == 0 || (y / dash) % 2 == 0) set(x, y, c);
}

void Canvas::fill(int x0, int y0, int x1, int y1, const PlotColor& c) {
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) hline(std::min(x0, x1), std::max(x0, x1), y, c);
}

int Canvas::text(int x, int y, const std::string& text, const PlotColor& c, int scale) {
    const std::vector<FontVertex> quads = text_quads(text);
    for (size_t q = 0; q + 3 < quads.size(); q += 4) {
        // Each quad is an axis-aligned segment: corners 0 and 2 are opposite.
        const int qx0 = x + static_cast<int>(std::lround(quads[q].x * scale));
        const int qy0 = y + static_cast<int>(std::lround(quads[q].y * scale));
        const int qx1 = x + static_cast<int>(std::lround(quads[q + 2].x * scale)) - 1;
        const int qy1 = y + static_cast<int>(std::lround(quads[q + 2].y * scale)) - 1;
        fill(qx0, qy0, qx1, qy1, c);
    }
    return text_width(text, scale);
}

int text_width(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

void write_png_atomically(const std::filesystem::path& path, const RgbaImage& image) {
    std::string png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.pixels.data(),
                                image.width * 4))
        throw std::runtime_error(path.string() + ": PNG encoding failed");
    write_file_atomic(path, png);
}

}  // namespace parallax
