#pragma once
// Frame-time plot as a PNG: frame time per frame (blue) against the refresh period (red)
// and the governor's budget (orange), resolution scale on a 0..1 axis (green), misses as
// red ticks along the bottom, grid lines every 5 ms (50 ms past 200 ms). No text: the report has the numbers.
#include <cstdint>
#include <filesystem>
#include <vector>

#include "runtime/frame/frame_record.hpp"
#include "runtime/frame/plot_canvas.hpp"

namespace parallax {

struct FrameTimePlotOptions {
    int width = 1200;
    int height = 400;
    double refresh_period_ms = 0.0;  // 0: not drawn
    double budget_ms = 0.0;          // 0: not drawn
};

// Throws std::invalid_argument on a size below 64x32.
RgbaImage draw_frame_time_plot(const std::vector<FrameRecord>& frames,
                               const FrameTimePlotOptions& options);
void write_frame_time_plot(const std::filesystem::path& path,
                           const std::vector<FrameRecord>& frames,
                           const FrameTimePlotOptions& options);

}  // namespace parallax
