#include "runtime/frame/frame_time_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

// Debian's libstb.so carries the implementation; only the declarations are needed here.
#include <stb_image_write.h>

#include "runtime/atomic_file.hpp"

namespace parallax {
namespace {

using Color = std::array<uint8_t, 4>;
constexpr Color kAxis{60, 60, 60, 255};
constexpr Color kGrid{225, 225, 225, 255};
constexpr Color kFrameTime{30, 90, 200, 255};
constexpr Color kRefresh{210, 40, 40, 255};
constexpr Color kBudget{240, 150, 20, 255};
constexpr Color kScale{40, 160, 60, 255};
constexpr Color kMiss{210, 40, 40, 255};

struct Canvas {
    RgbaImage& image;

    void set(int x, int y, const Color& c) {
        if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
        const size_t i = (static_cast<size_t>(y) * static_cast<size_t>(image.width) +
                          static_cast<size_t>(x)) * 4;
        std::copy(c.begin(), c.end(), image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    }
    // Bresenham: exact integer steps, no dependence on anti-aliasing state.
    void line(int x0, int y0, int x1, int y1, const Color& c) {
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
    void hline(int x0, int x1, int y, const Color& c, int dash = 0) {
        for (int x = x0; x <= x1; ++x) {
            if (dash == 0 || (x / dash) % 2 == 0) set(x, y, c);
        }
    }
};

// The plot area inside the image, and the mapping from (frame, value) into it.
struct PlotArea {
    int left, top, right, bottom;
    double frames, max_ms;

    int x(double frame) const {
        const double t = frames > 1 ? frame / (frames - 1) : 0.0;
        return left + static_cast<int>(std::lround(t * (right - left)));
    }
    int y(double value, double max_value) const {
        const double t = std::clamp(value / max_value, 0.0, 1.0);
        return bottom - static_cast<int>(std::lround(t * (bottom - top)));
    }
};

void append_bytes(void* context, void* data, int size) {
    static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                               static_cast<size_t>(size));
}

}  // namespace

RgbaImage draw_frame_time_plot(const std::vector<FrameRecord>& frames,
                               const FrameTimePlotOptions& options) {
    if (options.width < 64 || options.height < 32) {
        throw std::invalid_argument("frame-time plot: image must be at least 64x32");
    }
    RgbaImage image;
    image.width = options.width;
    image.height = options.height;
    image.pixels.resize(static_cast<size_t>(image.width) * static_cast<size_t>(image.height) * 4);
    for (size_t i = 0; i < image.pixels.size(); i += 4) {
        std::copy(std::begin(kPlotBackground), std::end(kPlotBackground),
                  image.pixels.begin() + static_cast<std::ptrdiff_t>(i));
    }
    Canvas canvas{image};

    // Room for twice the refresh period and for the slowest frame short of the worst 2%: a
    // few enormous stalls should not flatten every other frame onto the axis, but a run whose
    // every frame is slow (lavapipe at native size) must still show its curve.
    std::vector<double> times;
    for (const FrameRecord& f : frames) times.push_back(f.frame_ms);
    std::sort(times.begin(), times.end());
    const double typical_slow = times.empty() ? 0.0 : times[static_cast<size_t>(0.98 * double(times.size() - 1))];
    const double reference = std::max({options.refresh_period_ms, options.budget_ms, 1.0});
    const double max_ms = std::max(2.0 * reference, 1.1 * typical_slow);

    const PlotArea area{40, 10, image.width - 10, image.height - 20,
                        static_cast<double>(std::max<size_t>(frames.size(), 1)), max_ms};
    const double grid_ms = max_ms > 200.0 ? 50.0 : 5.0;  // at most ~40 lines
    for (double ms = grid_ms; ms < max_ms; ms += grid_ms) {
        canvas.hline(area.left, area.right, area.y(ms, max_ms), kGrid);
    }
    if (options.budget_ms > 0) {
        canvas.hline(area.left, area.right, area.y(options.budget_ms, max_ms), kBudget, 6);
    }
    if (options.refresh_period_ms > 0) {
        canvas.hline(area.left, area.right, area.y(options.refresh_period_ms, max_ms), kRefresh, 6);
    }

    for (size_t i = 0; i < frames.size(); ++i) {
        const FrameRecord& f = frames[i];
        const int x = area.x(static_cast<double>(i));
        if (f.missed) canvas.line(x, area.bottom + 3, x, area.bottom + 12, kMiss);
        if (i == 0) {
            canvas.set(x, area.y(f.frame_ms, max_ms), kFrameTime);
            continue;
        }
        const FrameRecord& p = frames[i - 1];
        const int px = area.x(static_cast<double>(i - 1));
        canvas.line(px, area.y(p.resolution_scale, 1.0), x, area.y(f.resolution_scale, 1.0), kScale);
        canvas.line(px, area.y(p.frame_ms, max_ms), x, area.y(f.frame_ms, max_ms), kFrameTime);
    }

    canvas.line(area.left, area.top, area.left, area.bottom, kAxis);
    canvas.line(area.left, area.bottom, area.right, area.bottom, kAxis);
    return image;
}

void write_frame_time_plot(const std::filesystem::path& path,
                           const std::vector<FrameRecord>& frames,
                           const FrameTimePlotOptions& options) {
    const RgbaImage image = draw_frame_time_plot(frames, options);
    std::string png;
    if (!stbi_write_png_to_func(append_bytes, &png, image.width, image.height, 4,
                                image.pixels.data(), image.width * 4)) {
        throw std::runtime_error(path.string() + ": PNG encoding failed");
    }
    write_file_atomic(path, png);
}

}  // namespace parallax
