// `parallax replay --measure-curves FILE` (docs/frame-loop.md, "Measured curves"): the
// governor's curves measured on the replay's own renderer and knobs, so the file holds
// exactly the knobs and levels the governor of the same replay will have, and over several
// poses along the trace rather than one framed view (a single pose underrated the shading
// rate's error along a trace 20x, docs/frame-loop.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "base/input_error.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/governor_knobs.hpp"
#include "runtime/panel_error.hpp"
#include "runtime/replay_session.hpp"
#include "runtime/utc_date.hpp"
#include "tracking/trace.hpp"

namespace parallax {
namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    const size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A probe frame: the pose and display time, and the frame before it (its motion-blur
// history: the previous frame's view-projection and object transforms).
struct ProbePose {
    Pose previous, pose;
    int64_t previous_ns = 0, display_ns = 0;
};

struct LevelMeasure {
    double gpu_ms = 0.0;               // over the poses: the sum of each pose's median
    std::vector<StereoImages> panels;  // per pose, the last frame's
};

class CurveProbe {
public:
    CurveProbe(StereoRenderer& renderer, std::vector<ProbePose> poses, int frames)
        : renderer_(renderer), poses_(std::move(poses)), frames_(frames) {}

    LevelMeasure measure() {
        LevelMeasure m;
        for (const ProbePose& p : poses_) {
            renderer_.render(p.previous, p.previous_ns);  // also takes a change's first-use costs
            std::vector<double> ms;
            for (int f = 0; f < frames_; ++f) {
                if (f > 0) renderer_.render(p.previous, p.previous_ns);
                ms.push_back(renderer_.render(p.pose, p.display_ns).gpu_ms);
            }
            m.gpu_ms += median(ms);
            m.panels.push_back(renderer_.read_back());
        }
        return m;
    }

    // Level 0 first, then each level against it, measured in the same pass over the
    // levels so the cost ratios see one machine load.
    GovernorCurve curve(int levels, const std::function<void(int)>& set_level,
                        const std::function<std::string(int)>& label) {
        set_level(0);
        const LevelMeasure full = measure();
        GovernorCurve c;
        c.levels.push_back(label(0));
        c.cost.push_back(1.0);
        c.error.push_back(0.0);
        for (int l = 1; l < levels; ++l) {
            set_level(l);
            const LevelMeasure m = measure();
            double error = 0.0;
            for (size_t i = 0; i < poses_.size(); ++i) error += panel_error(full.panels[i], m.panels[i]).rmse;
            c.levels.push_back(label(l));
            c.cost.push_back(full.gpu_ms > 0.0 ? m.gpu_ms / full.gpu_ms : 1.0);
            c.error.push_back(error / double(poses_.size()));
        }
        set_level(0);
        return c;
    }

private:
    StereoRenderer& renderer_;
    std::vector<ProbePose> poses_;
    int frames_;
};

// Mid-points of `count` equal spans of the played part of the trace, placed in the scene
// as the replay places them; each with the pose one refresh before.
std::vector<ProbePose> probe_poses(const Trace& trace, const TraceAnchor& anchor, double seconds, double refresh_hz,
                                   int count) {
    const int64_t t0 = trace.samples.front().t_ns;
    const int64_t span = std::llround(seconds * 1e9);
    const int64_t period = std::llround(1e9 / refresh_hz);
    std::vector<ProbePose> poses;
    for (int i = 0; i < count; ++i) {
        const int64_t t = std::max(period, span * (2 * i + 1) / (2 * count));
        poses.push_back({to_scene(anchor, pose_at(trace, t0 + t - period)), to_scene(anchor, pose_at(trace, t0 + t)),
                         t - period, t});
    }
    return poses;
}

}  // namespace

GovernorCurves ReplaySession::measure_curves(const CurveProbeOptions& options,
                                             const std::function<void(const std::string&)>& progress) {
    if (options.poses < 1) throw InputError("--curve-poses: expected at least 1");
    if (options.frames < 1) throw InputError("--curve-frames: expected at least 1");
    restore_start_settings();
    const Trace& trace = in_.trace.trace;
    CurveProbe probe(*renderer_,
                     probe_poses(trace, anchor_trace(trace.samples.front().pose, start_), in_.seconds, in_.refresh_hz,
                                 options.poses),
                     options.frames);
    GovernorCurves curves{curves_scene_name(in_.spec.scene, in_.scene.name), in_.hmd.name, double(in_.spec.scale), {}};
    const std::string how = "parallax replay --measure-curves on " + ctx_.device_name() + ", " +
                            std::to_string(options.poses) + " poses along " + in_.trace.name + ", " +
                            std::to_string(options.frames) + " frames per pose and level, " + utc_date();

    const std::vector<double> scales = governor_config(in_.spec).resolution_scales;
    auto scale_label = [&](int l) {
        char text[32];
        std::snprintf(text, sizeof text, "scale %.3f", scales[size_t(l)]);
        return std::string(text);
    };
    GovernorCurve resolution = probe.curve(
        int(scales.size()), [&](int l) { renderer_->set_resolution_scale(float(scales[size_t(l)])); }, scale_label);
    resolution.measured = how;
    curves.knobs["resolution"] = resolution;
    if (progress) progress("resolution: " + std::to_string(scales.size()) + " levels");

    GovernorKnobs knobs(*renderer_, supported_sample_counts(ctx_));
    for (QualityKnob* knob : knobs.active()) {
        const std::string name = knob->name();
        GovernorCurve curve = probe.curve(
            knob->level_count(), [knob](int l) { knob->set_level(l); },
            [&name](int l) { return name + " level " + std::to_string(l); });
        curve.measured = how;
        curves.knobs[name] = curve;
        if (progress) progress(name + ": " + std::to_string(knob->level_count()) + " levels");
    }
    restore_start_settings();
    return curves;
}

}  // namespace parallax
