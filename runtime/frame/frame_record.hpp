#pragma once
// One frame as the report sees it: the `per_frame` entries of the replay report, plus the
// timestamps the timeline needs. Times in ns on the loop's monotonic clock; durations in ms.
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace parallax {

// One pass of a frame on the GPU, placed on the loop's clock from the device's timestamps
// (calibrated against CLOCK_MONOTONIC, gpu_timer.hpp). `submit` counts the frame's queue
// submissions from 0 (the scene, then the composite).
struct GpuPassSlice {
    std::string pass;
    int submit = 0;
    int64_t begin_ns = 0;
    int64_t end_ns = 0;
};

// The tone mapper's meter for the frame (render/stereo_renderer.hpp Exposure), when the
// scene asks for tone mapping: geometric-mean luminance of both eyes and the adapted one.
struct FrameExposure {
    double frame_luminance = 0.0;
    double adapted_luminance = 0.0;
};

struct FrameRecord {
    int64_t index = 0;
    int64_t wake_ns = 0;          // wait_frame returned: the frame's work started
    int64_t pose_sample_ns = 0;   // the pose it shows was sampled
    int64_t render_begin_ns = 0;  // view data written, GPU work submitted
    int64_t ready_ns = 0;         // complete, handed to the display
    int64_t predicted_display_ns = 0;
    int64_t display_ns = 0;       // when it was actually shown (later than predicted if missed)
    int64_t vsync_ns = 0;         // the refresh that latched it
    double cpu_ms = 0.0;
    double gpu_ms = 0.0;
    double frame_ms = 0.0;        // start to complete: what has to fit the budget
    double margin_ms = 0.0;       // pacer safety margin the frame was scheduled with
    bool missed = false;
    // Refreshes the frame was scheduled to be shown for: 1 unlocked, N under a divisor lock.
    int divisor = 1;
    int quality_level = 0;
    double resolution_scale = 1.0;
    // Angle between the shown pose and the true pose at display_ns, before and after
    // timewarp; NaN when the work cannot tell (no ground truth).
    double prediction_error_deg = std::numeric_limits<double>::quiet_NaN();
    double display_error_deg = std::numeric_limits<double>::quiet_NaN();
    // Rotation between the predicted pose the eyes were rendered for and the late-latched
    // pose the panel was warped to; NaN when the work does not say (frame_work.hpp).
    double timewarp_deg = std::numeric_limits<double>::quiet_NaN();
    // The orientation the panel showed (w, x, y, z), so per-refresh errors can be worked out
    // from the records afterwards; empty when the work does not say.
    std::optional<std::array<double, 4>> shown_orientation;
    // Empty when the work has no device timestamps on the host clock.
    std::vector<GpuPassSlice> gpu_passes;
    std::optional<FrameExposure> exposure;
};

}  // namespace parallax
