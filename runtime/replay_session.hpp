#pragma once
// One replay set up once and run as often as asked: the headset, scene, trace and renderer
// of `parallax replay` (runtime/commands/replay_command.cpp) and of each case of `parallax
// budget` (runtime/commands/budget_command.cpp), which runs its cases' replays in turn so
// that a change of the machine's load touches every case alike. Each run() builds a fresh
// clock, simulated display, governor, work and frame loop around the same renderer.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/hmd/hmd_profile.hpp"
#include "render/multiview_probe.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_renderer.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/frame_loop.hpp"
#include "runtime/governor_curves.hpp"
#include "runtime/replay_work.hpp"
#include "runtime/start_calibration.hpp"

namespace parallax {

namespace vk {
class VulkanContext;
}

// What a replay is, everything but where its files go: `parallax replay`'s flags (the
// InputErrors name them) and a budget case.
struct ReplaySpec {
    std::string scene;  // empty: the embedded scene
    std::string trace;  // empty: the embedded synthetic look-around
    bool still = false;  // instead of a trace: the scene's start pose, held for the whole run
    // --pose X,Y,Z,QX,QY,QZ,QW: where the trace starts (its first sample is placed here, the
    // rest relative to it); nullopt: framed for the scene (initial_pose), which views a scene
    // file's whole bounds from afar.
    std::optional<std::string> pose;
    std::string hmd;    // empty: the default headset
    double rate = 0.0;  // 0: the headset's refresh rate
    bool offline = false;
    double seconds = 0.0;  // 0: the trace's length
    int64_t max_frames = 0;  // 0: no limit (seconds decides)
    bool no_governor = false;
    bool no_timewarp = false;
    bool no_divisor_lock = false;
    // Realtime and governed: start at full quality instead of the level the calibration
    // frames choose before the clock runs (docs/frame-loop.md, "Calibrated start").
    bool no_start_calibration = false;
    // Under a divisor lock: "cap", the pacer's whole margin cap (no tail frame misses its
    // slot); "learned", the margin learned from the frames' spread (a younger pose).
    std::string locked_margin = "cap";
    // native: every panel pixel every frame, as a headset compositor writes them;
    // follow-scale: the panel passes shrink with the governor's scale (cheaper, not a headset).
    std::string panel = "native";
    float scale = 1.0f;
    std::string predictor;
    std::string stereo = "auto";
    std::string distortion = "mesh";
    uint32_t msaa = 0;  // --msaa; 0: the scene's
    std::string foveation;  // --foveation; empty: the scene's
    bool work_counters = false;  // pipeline statistics per pass (RendererOptions::work_counters)
    // The governor's measured curves (runtime/governor_curves.hpp); empty: none, and the
    // ladder is the fixed order.
    std::string curves;
    // "trade" (with curves: the ladder by the measured trade), "fixed" (the fixed order even
    // with curves: the comparison); empty: trade when there are curves.
    std::string ladder;
    // Replaces the scene's "effects" block (a budget case's "effects"); nullopt: the scene's.
    std::optional<Effects> effects;
};

// Throws InputError naming the flag of a value out of range.
void check_replay_spec(const ReplaySpec& spec);

// The governor's configuration for a replay. Governed: the default steps scaled by
// --scale. Fixed (--no-governor): one level, so the loop runs at --scale throughout and
// the report still logs the level.
BudgetGovernorConfig governor_config(const ReplaySpec& spec);

// `replay --measure-curves`: how many poses along the trace, and frames per pose and level
// (the median GPU time of them; one more first, unmeasured, after every change).
struct CurveProbeOptions {
    int poses = 4;
    int frames = 3;
};

struct ReplayLoopRun {
    FrameLoopResult result;  // with its frames (spooled to disk while the loop ran)
    // Realtime: the start's measured frames (runtime/start_calibration.hpp), in order; the
    // last one's level is the one the loop starts at and its time the pacer's first
    // estimate. Empty offline.
    std::vector<CalibrationFrame> calibration;
    std::vector<double> refresh_display_error_deg;  // per refresh
    std::map<std::string, double> mean_pass_gpu_ms;
    std::vector<FrameWorkCounters> counters;  // per frame; empty without work counters
    double wall_s = 0.0;
    int64_t frame_budget_ns = 0;
    std::string predictor;
    bool ladder_by_trade = false;   // the governor's ladder was planned from measured curves
    std::vector<JointLevels> ladder;  // the governor's rungs: resolution index, then each knob's level
};

// What a replay reads from files, loaded and checked before any device exists, so that bad
// input is refused without starting one.
struct ReplayInputs {
    ReplaySpec spec;
    HmdProfile hmd;
    Scene scene;
    LoadedTrace trace;
    double seconds = 0.0;     // how much of the trace plays
    double refresh_hz = 0.0;
    std::optional<GovernorCurves> curves;  // spec.curves, checked against the scene, headset and scale
};
// Throws InputError on bad input (check_replay_spec, the files, a trace too short).
ReplayInputs load_replay_inputs(const ReplaySpec& spec);

class ReplaySession {
public:
    // Builds the renderer (the session keeps the inputs: the renderer reads the scene) and
    // renders one warm-up frame.
    ReplaySession(vk::VulkanContext& ctx, ReplayInputs inputs);
    ~ReplaySession();
    ReplaySession(const ReplaySession&) = delete;
    ReplaySession& operator=(const ReplaySession&) = delete;

    struct Hooks {
        FrameCapture capture;  // read-back frames, every capture_interval_ns
        int64_t capture_interval_ns = 0;
        std::function<void(const FrameRecord&)> on_frame;
    };
    // One replay of the spec from the start of the trace. Throws InputError when it is too
    // short for one frame.
    ReplayLoopRun run(const Hooks& hooks);
    ReplayLoopRun run() { return run(Hooks{}); }

    const ReplaySpec& spec() const { return in_.spec; }
    const HmdProfile& hmd() const { return in_.hmd; }
    const Scene& scene() const { return in_.scene; }
    const std::string& trace_name() const { return in_.trace.name; }
    const Pose& start_pose() const { return start_; }  // the trace's first sample's place
    std::string scene_label() const;
    double refresh_hz() const { return in_.refresh_hz; }
    double seconds() const { return in_.seconds; }
    const StereoDecision& stereo() const { return stereo_; }
    StereoRenderer& renderer() { return *renderer_; }
    const StereoRenderer& renderer() const { return *renderer_; }
    // Offline never consults the governor (its decisions would depend on measured time and
    // break identical images); nor does a fixed scale (--no-governor).
    bool governor_acts() const { return !in_.spec.no_governor && !in_.spec.offline; }
    bool divisor_lock_acts() const { return !in_.spec.no_divisor_lock && !in_.spec.offline; }
    // The governor chooses its start from calibration frames (runtime/start_calibration.hpp).
    bool start_calibration_acts() const { return governor_acts() && !in_.spec.no_start_calibration; }
    // True when the governor's ladder is planned from the measured curves.
    bool ladder_by_trade() const { return in_.curves && in_.spec.ladder != "fixed" && governor_acts(); }

    // The frame at the session's full quality (its start scale, every knob at level 0) for
    // these poses: a replay's reference (runtime/replay_quality.hpp). Leaves the renderer
    // so; the next run() starts from it anyway.
    StereoImages render_full_quality(const Pose& render_pose, const Pose& display_pose, int64_t display_ns);

    // Every governor knob's curve and the resolution's, measured on this session's own
    // renderer (runtime/replay_curves.cpp): per level, the frame's GPU time over level 0's
    // and the native-panel RMSE against level 0, over poses spread along the trace, each
    // knob alone with the others at level 0. `progress` gets one line per knob.
    GovernorCurves measure_curves(const CurveProbeOptions& options,
                                  const std::function<void(const std::string&)>& progress);

private:
    void restore_start_settings();

    vk::VulkanContext& ctx_;
    ReplayInputs in_;  // the renderer keeps in_.scene by reference: declared before it
    StereoDecision stereo_;
    std::unique_ptr<StereoRenderer> renderer_;
    Pose start_;
    float per_vertex_beyond_ = 0.0f;  // as built: each run starts from it
    uint32_t msaa_samples_ = 1;              // likewise
    PostFilter post_filter_ = PostFilter::None;
    EffectSamples effect_samples_;  // likewise
    uint32_t shadow_resolution_ = 0;  // likewise (0: no cascaded shadows)
    std::optional<Foveation> foveation_;  // likewise (the foveation knobs move it)
};

}  // namespace parallax
