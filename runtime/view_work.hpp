#pragma once
// The frame work of `parallax view`.
//   PresentingWork  wraps any FrameWork (ReplayWork for traces, LivePoseWork otherwise):
//                   polls window events as the frame's pose-free CPU work and, after the
//                   inner render, blits both panel layers into the swapchain (the copy is
//                   part of the frame's cost); the display clock queues it at the vsync
//   LivePoseWork    a live pose source (HID IMU, mouse): the newest sample is fed to the
//                   predictor and predicted to the display time, sampled again for the
//                   timewarp; no ground truth, so pose errors are NaN (null in the report)
//   MousePoseSource left-drag yaw/pitch as a PoseSource, stamped when read
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_work.hpp"
#include "runtime/replay_work.hpp"
#include "runtime/window/glfw_window.hpp"
#include "runtime/window/swapchain.hpp"
#include "tracking/pose_predictor.hpp"
#include "tracking/pose_source.hpp"

namespace parallax {

class PresentingWork final : public FrameWork {
public:
    // All references must outlive the work.
    PresentingWork(FrameWork& inner, StereoRenderer& renderer, Swapchain& swapchain, ViewWindow& window);

    void cpu_work_before_pose(const FrameContext& frame) override;
    void sample_pose(int64_t now_ns) override { inner_.sample_pose(now_ns); }
    void predict(int64_t display_ns) override { inner_.predict(display_ns); }
    double render(double resolution_scale) override;
    FrameErrors present(const DisplayedFrame& frame) override { return inner_.present(frame); }

private:
    FrameWork& inner_;
    StereoRenderer& renderer_;
    Swapchain& swapchain_;
    ViewWindow& window_;
};

class MousePoseSource final : public PoseSource {
public:
    explicit MousePoseSource(const ViewWindow& window) : window_(window) {}
    std::optional<PoseSample> latest(int64_t now_ns) override;
    PoseSourceState state() const override { return PoseSourceState::Streaming; }
    std::string describe() const override { return "mouse"; }

private:
    const ViewWindow& window_;
};

class LivePoseWork final : public FrameWork {
public:
    // The first sample is anchored onto `scene_start` (as replay anchors a trace); until
    // one arrives the frame shows `scene_start`.
    LivePoseWork(Clock& clock, StereoRenderer& renderer, PoseSource& source, const Pose& scene_start,
                 std::unique_ptr<PosePredictor> predictor, bool timewarp);

    void cpu_work_before_pose(const FrameContext&) override {}
    void sample_pose(int64_t now_ns) override;
    void predict(int64_t display_ns) override;
    double render(double resolution_scale) override;
    // No ground truth live: only the timewarp's rotation is known.
    FrameErrors present(const DisplayedFrame&) override {
        FrameErrors errors;
        errors.timewarp_deg = timewarp_deg_;
        return errors;
    }

    const PosePredictor& predictor() const { return *predictor_; }

private:
    Pose predicted_at(int64_t display_ns) const;

    Clock& clock_;
    StereoRenderer& renderer_;
    PoseSource& source_;
    Pose scene_start_;
    std::unique_ptr<PosePredictor> predictor_;
    bool timewarp_;
    std::optional<TraceAnchor> anchor_;
    int64_t newest_ns_ = 0;
    int64_t display_ns_ = 0;
    double scale_ = -1.0;
    Pose predicted_, warp_target_;
    double timewarp_deg_ = 0.0;  // of the last frame; per frame in the FrameRecords
};

}  // namespace parallax
