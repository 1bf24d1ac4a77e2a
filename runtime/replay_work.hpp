#pragma once
// The renderer and a head-motion trace as the frame loop's FrameWork: what `parallax
// replay` runs each frame.
//   sample_pose   the tracker's newest sample: the trace is played back on the loop's clock
//                 (trace time zero at the loop start) and every sample up to `now` is fed
//                 to the predictor, at the trace's own rate, as a real tracker would
//   predict       the predictor's pose at the frame's predicted display time
//   render        scene pass for that pose (submit 1), then late latching: the samples
//                 that arrived meanwhile are fed, the pose is predicted again to the same
//                 display time and the distortion pass timewarps (rotation only) to it
//                 (submit 2); without timewarp the distortion pass uses the render pose
//   present       errors against the trace's true pose at the actual display time
// Offline, every time is taken from the fixed schedule (no clock reads), so two runs see
// the same poses and render the same images.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_work.hpp"
#include "tracking/pose_predictor.hpp"
#include "tracking/trace.hpp"

namespace parallax {

// Places a trace in the scene: a rigid transform that maps the trace's first pose onto the
// scene's start pose, so the first frame is framed like `parallax render` and the head
// motion after it is the trace's. Rigid, so rotation errors are the same in both frames.
struct TraceAnchor {
    glm::dquat rotation{1.0, 0.0, 0.0, 0.0};
    glm::dvec3 translation{0.0};
};
TraceAnchor anchor_trace(const Pose& trace_first, const Pose& scene_start);
Pose to_scene(const TraceAnchor& anchor, const Pose& trace_pose);

// The trace a replay (or `parallax view --source trace`) plays: the file, or with an empty
// path the embedded default (docs/frame-loop.md). Throws InputError on a bad file.
struct LoadedTrace {
    Trace trace;
    std::string name;
};
LoadedTrace load_trace(const std::string& path);

struct ReplayWorkConfig {
    std::string predictor;  // a name from predictor_registry.hpp; empty: the default
    bool timewarp = true;
    bool offline = false;
    // Offline only: the timewarp pose is sampled this long before the display time (what
    // a realtime frame that completes just before its latch would see).
    int64_t offline_warp_lead_ns = 0;
    // Capture (read back) the first frame displayed at or after every multiple of this
    // interval since the start; 0: never. Read-back costs time, so realtime runs keep it
    // sparse.
    int64_t capture_interval_ns = 0;
};

// One frame's work counters (with RendererOptions::work_counters): both submits' passes,
// the forward pass's draw calls, descriptor and pipeline binds, the bytes uploaded.
struct FrameWorkCounters {
    std::vector<PassCounters> passes;
    uint32_t draw_calls = 0;
    uint32_t descriptor_binds = 0;
    uint32_t pipeline_binds = 0;
    uint64_t uploaded_bytes = 0;
};

// A captured frame: the panel images that were shown, and what they were rendered for —
// enough to render the same frame again at another quality (runtime/replay_quality.hpp).
struct CapturedFrame {
    int64_t index = 0;
    const StereoImages& images;
    Pose render_pose;   // scene space: the predicted pose the eyes were rendered for
    Pose display_pose;  // scene space: the late pose the panel was warped to
    int64_t predicted_display_ns = 0;
};
using FrameCapture = std::function<void(const CapturedFrame& frame)>;

class ReplayWork final : public FrameWork {
public:
    // `trace` must not be empty. The renderer and clock must outlive the work.
    ReplayWork(Clock& clock, StereoRenderer& renderer, Trace trace, const TraceAnchor& anchor,
               const ReplayWorkConfig& config, FrameCapture capture = {});

    void cpu_work_before_pose(const FrameContext& frame) override;
    void sample_pose(int64_t now_ns) override;
    void predict(int64_t display_ns) override;
    double render(double resolution_scale) override;
    FrameErrors present(const DisplayedFrame& frame) override;
    // The last frame's passes from the device timestamps: submit 0 the scene, 1 the composite.
    std::vector<GpuPassSlice> gpu_passes() const override { return gpu_passes_; }

    // Display error per refresh, not per frame: for every refresh from the first frame's
    // vsync to the last one's, the angle between the orientation on the panel (the newest
    // frame latched at or before that refresh, after timewarp) and the trace's true one at
    // that refresh's display time (vsync + `vsync_to_display_ns`). A repeated frame counts
    // at each refresh it is shown, so judder shows up here and not in display_error_deg.
    // `frames` are this work's frames, in order (their shown_orientation, in trace space).
    std::vector<double> refresh_display_error_deg(const std::vector<FrameRecord>& frames, int64_t period_ns,
                                                  int64_t vsync_to_display_ns);

    // Per frame, in order, when the renderer counts work (RendererOptions::work_counters,
    // `parallax budget`'s short runs); empty otherwise, so a long replay's memory stays flat.
    const std::vector<FrameWorkCounters>& work_counters() const { return counters_; }
    // Mean GPU milliseconds of each pass over all frames.
    std::map<std::string, double> mean_pass_gpu_ms() const;
    const std::string& predictor_name() const { return predictor_name_; }

private:
    int64_t host_time(size_t sample) const;
    Pose truth_at(int64_t host_ns);
    // Feeds the predictor every trace sample stamped at or before `now_ns` (host time).
    void feed_until(int64_t now_ns);
    // A frame running late can sample poses stamped after its predicted display time (it
    // will miss and be shown later); it then shows the newest pose rather than predict
    // backwards, which the predictors refuse.
    int64_t prediction_target(int64_t display_ns) const;

    Clock& clock_;
    StereoRenderer& renderer_;
    Trace trace_;
    TraceAnchor anchor_;
    ReplayWorkConfig config_;
    FrameCapture capture_;
    std::unique_ptr<PosePredictor> predictor_;
    std::string predictor_name_;

    FrameContext frame_;
    size_t next_sample_ = 0;
    int64_t newest_sample_ns_ = 0;
    std::optional<FrameExposure> exposure_;  // of the last rendered frame
    size_t truth_hint_ = 0;
    Pose predicted_;     // rendered with
    Pose warp_target_;   // composited to (== predicted_ without timewarp)
    int64_t next_capture_ns_ = 0;
    double scale_ = -1.0;
    // Of the last frame: the rotation the timewarp applied (render pose to display pose).
    // Per-frame values live in the FrameRecords (present() hands them over), not here, so
    // the work's memory does not grow with the run.
    double timewarp_deg_ = 0.0;
    std::vector<GpuPassSlice> gpu_passes_;
    std::vector<FrameWorkCounters> counters_;
    std::map<std::string, std::pair<double, int64_t>> pass_ms_;  // sum, count
};

}  // namespace parallax
