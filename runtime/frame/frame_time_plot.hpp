#pragma once
// Frame-time plot as a PNG, in stacked panels over one frame axis:
//   1. frame time (ms) per frame against the refresh period and the governor's budget,
//      missed frames as ticks in a strip under the panel;
//   2. the resolution scale (0..1), on its own axis;
//   3. cadence: the refreshes each frame was on the panel, and the divisor lock it was
//      scheduled with (only for records with vsync times, i.e. frame-loop runs).
// A title, an optional subtitle (the run's figures), labelled axes with units and tick
// values, a legend per panel right of it, and optional vertical markers (a mode switch).
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "runtime/frame/frame_record.hpp"
#include "runtime/frame/plot_canvas.hpp"

namespace parallax {

struct PlotMarker {
    double frame = 0.0;  // the line is drawn before this frame
    std::string label;
};

struct FrameTimePlotOptions {
    int width = 1200;
    int height = 720;
    std::string title = "Frame time per frame";
    std::string subtitle;
    double refresh_period_ms = 0.0;  // 0: not drawn
    double budget_ms = 0.0;          // 0: not drawn
    bool scale_panel = true;
    bool cadence_panel = true;  // needs the records' vsync_ns
    std::vector<PlotMarker> markers;
};

// Where things are drawn (tests look for ink there).
struct FrameTimePlotLayout {
    PlotRect title;
    PlotRect frame_time;  // the panels' plot areas
    PlotRect scale;       // empty (all 0) when not drawn
    PlotRect cadence;
    PlotRect x_axis_label;
};
FrameTimePlotLayout frame_time_plot_layout(const FrameTimePlotOptions& options);

// Throws std::invalid_argument on a size below 480x360.
RgbaImage draw_frame_time_plot(const std::vector<FrameRecord>& frames,
                               const FrameTimePlotOptions& options);
void write_frame_time_plot(const std::filesystem::path& path,
                           const std::vector<FrameRecord>& frames,
                           const FrameTimePlotOptions& options);

}  // namespace parallax
