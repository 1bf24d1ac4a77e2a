#include "runtime/frame/frame_time_plot.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/frame/plot_canvas.hpp"

namespace parallax {
namespace {

constexpr PlotColor kFrameTime{30, 90, 200, 255};
constexpr PlotColor kRefresh{210, 40, 40, 255};
constexpr PlotColor kBudget{240, 150, 20, 255};
constexpr PlotColor kScale{40, 160, 60, 255};
constexpr PlotColor kMiss{210, 40, 40, 255};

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

}  // namespace

RgbaImage draw_frame_time_plot(const std::vector<FrameRecord>& frames,
                               const FrameTimePlotOptions& options) {
    if (options.width < 64 || options.height < 32) {
        throw std::invalid_argument("frame-time plot: image must be at least 64x32");
    }
    RgbaImage image = blank_plot_image(options.width, options.height);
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
        canvas.hline(area.left, area.right, area.y(ms, max_ms), kPlotGrid);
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

    canvas.line(area.left, area.top, area.left, area.bottom, kPlotAxis);
    canvas.line(area.left, area.bottom, area.right, area.bottom, kPlotAxis);
    return image;
}

void write_frame_time_plot(const std::filesystem::path& path,
                           const std::vector<FrameRecord>& frames,
                           const FrameTimePlotOptions& options) {
    write_png_atomically(path, draw_frame_time_plot(frames, options));
}

}  // namespace parallax
