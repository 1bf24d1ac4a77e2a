#include "runtime/replay_session.hpp"

#include <algorithm>
#include <cmath>

#include "base/input_error.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/antialiasing_flag.hpp"
#include "runtime/foveation_flag.hpp"
#include "runtime/distortion_flag.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_spool.hpp"
#include "runtime/frame/measured_knob.hpp"
#include "runtime/frame/simulated_display.hpp"
#include "runtime/scene_setup.hpp"
#include "runtime/start_calibration.hpp"
#include "runtime/governor_knobs.hpp"

namespace parallax {
namespace {

// The offline timewarp sample: this long before the latch (the distortion pass's share).
constexpr int64_t kOfflineCompositeNs = 2'000'000;
// A still run without --seconds: long enough for any frame count asked (max_frames stops it).
constexpr double kStillMarginS = 1.0;

double trace_seconds(const Trace& trace) {
    return 1e-9 * double(trace.samples.back().t_ns - trace.samples.front().t_ns);
}

}  // namespace

BudgetGovernorConfig governor_config(const ReplaySpec& spec) {
    BudgetGovernorConfig config;
    if (spec.no_governor) {
        config.resolution_scales = {double(spec.scale)};
        return config;
    }
    for (double& s : config.resolution_scales) s *= spec.scale;
    return config;
}

namespace {

// The head held still: two samples of one pose (identity; the anchor puts it at the
// scene's start pose) spanning the run.
LoadedTrace still_trace(double seconds) {
    Trace trace;
    trace.samples.push_back({0, Pose{}});
    trace.samples.push_back({std::llround(seconds * 1e9), Pose{}});
    return {std::move(trace), "still: the scene's start pose"};
}

const GovernorCurve& curve_for(const GovernorCurves& curves, const std::string& source, const std::string& knob) {
    const auto it = curves.knobs.find(knob);
    if (it == curves.knobs.end())
        throw InputError(source + ": no curve for the governor's knob " + knob +
                         " (parallax replay --measure-curves measures every knob of the run)");
    return it->second;
}

}  // namespace

void check_replay_spec(const ReplaySpec& s) {
    if (s.rate < 0.0 || !std::isfinite(s.rate)) throw InputError("--rate: expected a positive refresh rate in Hz");
    if (s.seconds < 0.0 || !std::isfinite(s.seconds)) throw InputError("--seconds: expected a positive duration");
    if (s.max_frames < 0) throw InputError("frames: expected a positive frame count");
    if (!(s.scale > 0.0f && s.scale <= 1.0f)) throw InputError("--scale: expected a value in (0, 1]");
    if (s.locked_margin != "cap" && s.locked_margin != "learned")
        throw InputError("--locked-margin: expected cap or learned, not '" + s.locked_margin + "'");
    if (s.pose) parse_pose(*s.pose);  // refused before the device starts
    if (s.panel != "native" && s.panel != "follow-scale")
        throw InputError("--panel: expected native or follow-scale, got '" + s.panel + "'");
    if (s.still && !s.trace.empty()) throw InputError("a still pose and a trace exclude each other");
    if (s.still && s.seconds <= 0.0 && s.max_frames <= 0)
        throw InputError("a still pose needs a duration or a frame count");
    if (!s.ladder.empty() && s.ladder != "trade" && s.ladder != "fixed")
        throw InputError("--ladder: expected trade or fixed, got '" + s.ladder + "'");
    if (s.ladder == "trade" && s.curves.empty()) throw InputError("--ladder trade: needs --curves (the measured trade)");
}

ReplayInputs load_replay_inputs(const ReplaySpec& spec) {
    check_replay_spec(spec);
    parse_stereo_choice(spec.stereo);
    RendererOptions ignored;
    apply_distortion_option(spec.distortion, ignored);
    ReplayInputs in{spec, resolve_hmd(spec.hmd.empty() ? default_hmd_name() : spec.hmd),
                    load_scene_or_default(spec.scene), {}, 0.0, 0.0, std::nullopt};
    light_if_unlit(in.scene, spec.scene);
    if (spec.effects) in.scene.effects = *spec.effects;
    in.refresh_hz = spec.rate > 0.0 ? spec.rate : in.hmd.refresh_hz;
    if (!spec.curves.empty()) {
        in.curves = load_governor_curves(spec.curves);
        require_curves_match(*in.curves, spec.curves, curves_scene_name(spec.scene, in.scene.name), in.hmd.name, spec.scale);
    }
    if (spec.still) {
        const double frames_s = spec.max_frames > 0 ? double(spec.max_frames) / in.refresh_hz + kStillMarginS : 0.0;
        in.trace = still_trace(std::max(spec.seconds, frames_s));
    } else {
        in.trace = load_trace(spec.trace);
    }
    const double trace_s = trace_seconds(in.trace.trace);
    in.seconds = spec.seconds > 0.0 ? spec.seconds : trace_s;
    if (in.seconds > trace_s + 1e-9)
        throw InputError(in.trace.name + ": trace is " + std::to_string(trace_s) + " s long, --seconds asks for more");
    if (spec.max_frames > 0 && double(spec.max_frames - 1) / in.refresh_hz > in.seconds)
        throw InputError("frames: " + std::to_string(spec.max_frames) + " frames at " + std::to_string(in.refresh_hz) +
                         " Hz need more than the " + std::to_string(in.seconds) + " s of " + in.trace.name);
    return in;
}

ReplaySession::ReplaySession(vk::VulkanContext& ctx, ReplayInputs inputs) : ctx_(ctx), in_(std::move(inputs)) {
    const ReplaySpec& spec = in_.spec;
    RendererOptions options;
    apply_distortion_option(spec.distortion, options);
    stereo_ = decide_stereo_mode(ctx_, parse_stereo_choice(spec.stereo));
    options.stereo = stereo_.mode;
    options.resolution_scale = spec.scale;
    // A headset's compositor writes every native panel pixel every refresh whatever the
    // render scale, so by default the panel passes do too; follow-scale shrinks them with
    // the governor (docs/rendering.md, "the panel scale"), the cheaper, older behaviour.
    options.panel_follows_scale = spec.panel == "follow-scale";
    options.work_counters = spec.work_counters;
    apply_msaa_option(spec.msaa, options);
    apply_foveation_option(spec.foveation, options);
    renderer_ = std::make_unique<StereoRenderer>(ctx_, in_.hmd, in_.scene, options);
    start_ = initial_pose(in_.scene, in_.hmd, spec.scene, spec.pose);
    per_vertex_beyond_ = renderer_->per_vertex_beyond();
    msaa_samples_ = renderer_->msaa_samples();
    post_filter_ = renderer_->post_filter();
    effect_samples_ = renderer_->effect_samples();
    shadow_resolution_ = renderer_->shadow_resolution();
    foveation_ = renderer_->foveation();
    // Warm-up outside the loop: first-use costs (pipeline caches, page faults) are not
    // frame costs and would only teach the governor something false.
    renderer_->render(start_);
}

ReplaySession::~ReplaySession() = default;

std::string ReplaySession::scene_label() const {
    return in_.spec.scene.empty() ? "embedded:" + in_.scene.name : in_.spec.scene;
}

// A previous run's governor (or a reference frame) may have moved the settings.
void ReplaySession::restore_start_settings() {
    renderer_->set_per_vertex_beyond(per_vertex_beyond_);
    renderer_->set_resolution_scale(in_.spec.scale);
    renderer_->set_effect_samples(effect_samples_);
    if (shadow_resolution_ > 0) renderer_->set_shadow_resolution(shadow_resolution_);
    const bool foveation_moved = foveation_ && (renderer_->foveation()->inset != foveation_->inset ||
                                                renderer_->foveation()->periphery_scale != foveation_->periphery_scale);
    if (renderer_->effect_samples() != effect_samples_ || renderer_->msaa_samples() != msaa_samples_ ||
        renderer_->shadow_resolution() != shadow_resolution_ ||
        renderer_->post_filter() != post_filter_ || foveation_moved) {
        renderer_->set_msaa(msaa_samples_);
        renderer_->set_post_filter(post_filter_);
        if (foveation_moved) {
            renderer_->set_periphery_scale(foveation_->periphery_scale);
            renderer_->set_inset(foveation_->inset);
        }
        renderer_->render(start_);  // the recompile's first-use costs stay out of the run, as at set-up
    }
}

StereoImages ReplaySession::render_full_quality(const Pose& render_pose, const Pose& display_pose, int64_t display_ns) {
    restore_start_settings();
    renderer_->render_scene(render_pose, display_ns);
    renderer_->composite(display_pose);
    return renderer_->read_back();
}

ReplayLoopRun ReplaySession::run(const Hooks& hooks) {
    restore_start_settings();
    SteadyClock clock;
    SimulatedDisplay display(simulated_display_config(in_.refresh_hz, in_.hmd.photon_latency_ms), clock);
    BudgetGovernorConfig config = governor_config(in_.spec);
    if (in_.curves && governor_acts()) {
        const GovernorCurve& resolution = curve_for(*in_.curves, in_.spec.curves, "resolution");
        if (resolution.cost.size() != config.resolution_scales.size())
            throw InputError(in_.spec.curves + ": knobs.resolution has " + std::to_string(resolution.cost.size()) +
                             " levels, the governor " + std::to_string(config.resolution_scales.size()));
        config.resolution_cost = resolution.cost;
        config.resolution_error = resolution.error;
        config.plan_by_trade = ladder_by_trade();
    }
    BudgetGovernor governor(config);
    // With curves, each knob reports its measured cost and error (the ladder is then
    // planned from them, or kept in the fixed order with --ladder fixed).
    GovernorKnobs knobs(*renderer_, supported_sample_counts(ctx_));
    std::vector<std::unique_ptr<MeasuredKnob>> measured;
    if (governor_acts())
        for (QualityKnob* knob : knobs.active()) {
            if (!in_.curves) {
                governor.add_knob(*knob);
                continue;
            }
            const GovernorCurve& curve = curve_for(*in_.curves, in_.spec.curves, knob->name());
            if (curve.cost.size() != size_t(knob->level_count()))
                throw InputError(in_.spec.curves + ": knobs." + knob->name() + " has " + std::to_string(curve.cost.size()) +
                                 " levels, the knob " + std::to_string(knob->level_count()));
            measured.push_back(std::make_unique<MeasuredKnob>(*knob, to_knob_curve(knob->name(), curve)));
            governor.add_knob(*measured.back());
        }

    ReplayWorkConfig work_config;
    work_config.predictor = in_.spec.predictor;
    work_config.timewarp = !in_.spec.no_timewarp;
    work_config.offline = in_.spec.offline;
    const int64_t first_vsync = display.next_vsync(0);
    work_config.offline_warp_lead_ns =
        display.display_time(first_vsync) - first_vsync + display.latch_lead_ns() + kOfflineCompositeNs;
    work_config.capture_interval_ns = hooks.capture ? hooks.capture_interval_ns : 0;
    const TraceAnchor anchor = anchor_trace(in_.trace.trace.samples.front().pose, start_);
    ReplayWork work(clock, *renderer_, in_.trace.trace, anchor, work_config, hooks.capture);

    FrameLoopConfig loop_config;
    loop_config.mode = in_.spec.offline ? FrameLoopMode::offline : FrameLoopMode::realtime;
    std::vector<CalibrationFrame> calibration;
    if (!in_.spec.offline) {
        StartCalibrationOptions start;
        start.calibrate = start_calibration_acts();
        start.divisor_lock = divisor_lock_acts();
        calibration = calibrate_start(*renderer_, start_, governor, clock, frame_budget_ns(display, loop_config.pacer), start);
        seed_loop(calibration, loop_config);
    }
    loop_config.max_frames = in_.spec.max_frames;
    // A still pose has no trace to run out of: a frame count alone ends it, however slowly a
    // loaded machine makes the realtime frames (its trace's end holds the same pose).
    const bool count_only = in_.spec.still && in_.spec.max_frames > 0 && in_.spec.seconds <= 0.0;
    loop_config.duration_ns = count_only ? 0 : std::llround(in_.seconds * 1e9);
    loop_config.cadence.enabled = !in_.spec.no_divisor_lock;
    loop_config.pacer.locked_margin_is_cap = in_.spec.locked_margin == "cap";
    // The records wait on disk while the loop runs, so a long replay's memory stays flat
    // (the soak, docs/testing.md); the report is built from them afterwards.
    FrameSpool spool;
    loop_config.keep_frames = false;
    loop_config.on_frame = [&spool, &hooks](const FrameRecord& r) {
        spool.append(r);
        if (hooks.on_frame) hooks.on_frame(r);
    };
    // Offline the loop reads the governor's level 0 (full quality at --scale) and never
    // lets it change.
    FrameLoop loop(clock, display, work, &governor, loop_config);
    ReplayLoopRun run;
    const int64_t wall_start = clock.now_ns();
    run.result = loop.run();
    run.calibration = std::move(calibration);
    run.wall_s = 1e-9 * double(clock.now_ns() - wall_start);
    run.result.frames = spool.read_all();
    if (run.result.frames.empty())
        throw InputError("--seconds: too short for one frame at " + std::to_string(in_.refresh_hz) + " Hz");
    const int64_t vsync_to_display = display.display_time(first_vsync) - first_vsync;
    run.refresh_display_error_deg =
        work.refresh_display_error_deg(run.result.frames, run.result.refresh_period_ns, vsync_to_display);
    run.mean_pass_gpu_ms = work.mean_pass_gpu_ms();
    run.counters = work.work_counters();
    run.frame_budget_ns = loop.frame_budget_ns();
    run.predictor = work.predictor_name();
    run.ladder_by_trade = governor.ordered_by_measured_trade();
    run.ladder = governor.ladder();
    return run;
}

}  // namespace parallax
