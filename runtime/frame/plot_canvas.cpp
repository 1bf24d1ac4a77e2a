#include "runtime/frame/plot_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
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

#include "base/atomic_file.hpp"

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

int draw_text_vertical(Canvas& canvas, int x, int y, const std::string& text, const PlotColor& c, int scale) {
    // Font space (u right, v down) turned a quarter counter-clockwise: u goes up from y,
    // v goes right from x.
    const std::vector<FontVertex> quads = text_quads(text);
    for (size_t q = 0; q + 3 < quads.size(); q += 4) {
        const int u0 = static_cast<int>(std::lround(quads[q].x * scale));
        const int v0 = static_cast<int>(std::lround(quads[q].y * scale));
        const int u1 = static_cast<int>(std::lround(quads[q + 2].x * scale));
        const int v1 = static_cast<int>(std::lround(quads[q + 2].y * scale));
        canvas.fill(x + v0, y - u0, x + v1 - 1, y - u1 + 1, c);
    }
    return text_width(text, scale);
}

PlotTicks PlotTicks::around(double lo, double hi, int target) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0.0, hi = 1.0;
    if (hi < lo) std::swap(lo, hi);
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const double raw = (hi - lo) / std::max(target, 1);
    const double decade = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw <= decade ? decade : raw <= 2 * decade ? 2 * decade : raw <= 5 * decade ? 5 * decade : 10 * decade;
    return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

std::vector<double> PlotTicks::values() const {
    std::vector<double> v;
    const long n = std::lround((hi - lo) / step);
    for (long i = 0; i <= n; ++i) v.push_back(lo + double(i) * step);
    return v;
}

std::string PlotTicks::label(double v) const {
    // Enough decimals that neighbouring ticks differ: 0 for steps >= 1, 1 for 0.5, 2 for 0.25.
    int decimals = 0;
    for (double s = step; decimals < 6 && std::abs(s - std::round(s)) > 1e-6; s *= 10.0) ++decimals;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, std::abs(v) < step * 1e-6 ? 0.0 : v);
    return buf;
}

PlotRect draw_legend(Canvas& canvas, int right, int top, const std::vector<LegendEntry>& entries, int scale) {
    const int pad = 3 * scale, swatch = 12 * scale, row = text_height(scale) + 4 * scale;
    int widest = 0;
    for (const LegendEntry& e : entries) widest = std::max(widest, text_width(e.label, scale));
    const PlotRect box{right - (pad + swatch + pad + widest + pad), top, right,
                       top + pad + row * static_cast<int>(entries.size())};
    canvas.fill(box.left, box.top, box.right, box.bottom, {255, 255, 255, 255});
    canvas.hline(box.left, box.right, box.top, kPlotAxis);
    canvas.hline(box.left, box.right, box.bottom, kPlotAxis);
    canvas.vline(box.left, box.top, box.bottom, kPlotAxis);
    canvas.vline(box.right, box.top, box.bottom, kPlotAxis);
    for (size_t i = 0; i < entries.size(); ++i) {
        const LegendEntry& e = entries[i];
        const int y0 = box.top + pad + row * static_cast<int>(i);
        const int mid = y0 + text_height(scale) / 2;
        const int x0 = box.left + pad, x1 = x0 + swatch;
        switch (e.mark) {
            case LegendMark::line: canvas.fill(x0, mid - scale / 2, x1, mid + scale / 2, e.color); break;
            case LegendMark::dashed:
                for (int d = 0; d < scale; ++d) canvas.hline(x0, x1, mid + d - scale / 2, e.color, 3 * scale);
                break;
            case LegendMark::tick: canvas.fill(x0 + swatch / 2 - scale / 2, y0, x0 + swatch / 2 + scale / 2, y0 + text_height(scale), e.color); break;
            case LegendMark::box: canvas.fill(x0, y0, x1, y0 + text_height(scale), e.color); break;
        }
        canvas.text(x1 + pad, y0, e.label, kPlotAxis, scale);
    }
    return box;
}

size_t inked_pixels(const RgbaImage& image, const PlotRect& r) {
    size_t n = 0;
    for (int y = std::max(r.top, 0); y <= std::min(r.bottom, image.height - 1); ++y)
        for (int x = std::max(r.left, 0); x <= std::min(r.right, image.width - 1); ++x) {
            const uint8_t* p = &image.pixels[(static_cast<size_t>(y) * static_cast<size_t>(image.width) + static_cast<size_t>(x)) * 4];
            n += !std::equal(p, p + 4, std::begin(kPlotBackground));
        }
    return n;
}

void write_png_atomically(const std::filesystem::path& path, const RgbaImage& image) {
    std::string png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4, image.pixels.data(),
                                image.width * 4))
        throw std::runtime_error(path.string() + ": PNG encoding failed");
    write_file_atomic(path, png);
}

}  // namespace parallax
