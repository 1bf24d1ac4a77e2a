#pragma once
// What a frame loop drives each frame, in this order:
//   cpu_work_before_pose  everything that does not need the head pose (input, animation,
//                         culling against a conservative frustum, command setup)
//   sample_pose           read the newest pose, as late as possible
//   predict               extrapolate it to the frame's display time and write the
//                         per-frame view data (view/projection per eye)
//   render                record and submit both eyes plus the distortion pass (which may
//                         timewarp with an even newer pose), wait for completion, return
//                         the GPU time measured with timestamp queries
//   present               the frame was shown: the work learns when, and may save it and
//                         report its pose errors against ground truth
// The loop measures wall time around these calls; in tests the work advances a fake clock.
#include <cstdint>
#include <limits>

#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/frame_record.hpp"

namespace parallax {

struct FrameContext {
    int64_t index = 0;
    int64_t run_start_ns = 0;  // loop start on the same clock: time zero for trace playback
    int64_t predicted_display_ns = 0;
    int64_t display_period_ns = 0;
    QualitySetting quality;
};

struct DisplayedFrame {
    int64_t index = 0;
    int64_t pose_sample_ns = 0;
    int64_t predicted_display_ns = 0;
    int64_t display_ns = 0;
    bool missed = false;
};

// What present() learns about the shown frame: its pose errors, and the exposure it was
// tone mapped with (nothing without tone mapping).
struct FrameErrors {
    double prediction_error_deg = std::numeric_limits<double>::quiet_NaN();
    double display_error_deg = std::numeric_limits<double>::quiet_NaN();
    double timewarp_deg = std::numeric_limits<double>::quiet_NaN();
    std::optional<std::array<double, 4>> shown_orientation;  // w, x, y, z
    std::optional<FrameExposure> exposure;
};

class FrameWork {
public:
    virtual ~FrameWork() = default;
    virtual void cpu_work_before_pose(const FrameContext& frame) = 0;
    virtual void sample_pose(int64_t now_ns) = 0;
    virtual void predict(int64_t display_ns) = 0;
    // Returns GPU milliseconds.
    virtual double render(double resolution_scale) = 0;
    virtual FrameErrors present(const DisplayedFrame& frame) = 0;
    // The last render()'s passes on the loop's clock, when the work can place them (device
    // timestamps calibrated to the host clock); empty otherwise.
    virtual std::vector<GpuPassSlice> gpu_passes() const { return {}; }
};

}  // namespace parallax
