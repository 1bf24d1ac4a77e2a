// parallax view: the frame loop on a real display. A GLFW window shows both eyes' panel
// images side by side through a FIFO swapchain; the display clock is the window's present
// timing (runtime/window/present_display_clock.hpp); poses come from the headset IMU if
// one is plugged in, else a trace, else the mouse. --report writes replay's report.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "render/multiview_probe.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/device_setup.hpp"
#include "runtime/antialiasing_flag.hpp"
#include "runtime/foveation_flag.hpp"
#include "runtime/distortion_flag.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/governor_knobs.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_loop.hpp"
#include "runtime/frame/frame_spool.hpp"
#include "runtime/frame/replay_report.hpp"
#include "base/input_error.hpp"
#include "runtime/output_files.hpp"
#include "runtime/replay_work.hpp"
#include "runtime/scene_setup.hpp"
#include "runtime/start_calibration.hpp"
#include "runtime/view_work.hpp"
#include "runtime/window/glfw_window.hpp"
#include "runtime/window/present_display_clock.hpp"
#include "runtime/window/swapchain.hpp"
#include "tracking/hidapi_transport.hpp"
#include "tracking/imu_pose_source.hpp"
#include "tracking/predictor_registry.hpp"

namespace parallax {
namespace {

// The window takes at most this share of the monitor in each direction.
constexpr double kMonitorShare = 0.9;
// When the monitor reports no size (some virtual servers), the window fits in this.
constexpr VkExtent2D kFallbackMonitor{1280, 720};
// Time for vkQueuePresentKHR between the frame's completion and its vsync.
constexpr int64_t kLatchLeadNs = 1'000'000;

struct ViewFlags {
    std::string scene;
    std::string hmd;
    std::string source = "auto";
    std::string trace;
    double seconds = 0.0;  // 0: until the window closes (or the trace ends)
    float scale = 1.0f;
    std::string distortion = "mesh";
    uint32_t msaa = 0;  // --msaa; 0: the scene's
    std::string foveation;  // --foveation; empty: the scene's
    std::string report;
    DeviceFlags device;
};

void check_flags(const ViewFlags& f) {
    if (f.source != "auto" && f.source != "hid" && f.source != "trace" && f.source != "mouse")
        throw InputError("--source: unknown source '" + f.source + "' (known: auto, hid, trace, mouse)");
    if (f.seconds < 0.0 || !std::isfinite(f.seconds)) throw InputError("--seconds: expected a positive duration");
    if (!(f.scale > 0.0f && f.scale <= 1.0f)) throw InputError("--scale: expected a value in (0, 1]");
    if (!f.trace.empty() && f.source != "auto" && f.source != "trace")
        throw InputError("--trace needs --source trace (or auto)");
}

bool headset_imu_present() {
    try {
        HidapiTransport transport;
        const ImuReaderConfig config;
        for (uint16_t product : config.product_ids)
            if (!transport.enumerate(config.vendor_id, product).empty()) return true;
    } catch (const std::runtime_error&) {
        // hidapi could not start (no hidraw access): no headset for us.
    }
    return false;
}

// auto: the headset if one is plugged in, else the trace named by --trace, else the mouse
// (interactive). --source trace without --trace plays the embedded default trace.
std::string resolve_source(const ViewFlags& f) {
    if (f.source != "auto") return f.source;
    if (headset_imu_present()) return "hid";
    return f.trace.empty() ? "mouse" : "trace";
}

// Both panels side by side at native size, shrunk to fit the monitor. Returns the factor.
double window_fit(const HmdProfile& hmd, VkExtent2D monitor) {
    if (monitor.width == 0 || monitor.height == 0) monitor = kFallbackMonitor;
    const double w = 2.0 * hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    return std::min({1.0, kMonitorShare * monitor.width / w, kMonitorShare * monitor.height / h});
}

BudgetGovernorConfig governor_config(float scale) {
    BudgetGovernorConfig config;
    for (double& s : config.resolution_scales) s *= scale;
    return config;
}

// The pose side of the frame: a trace (with ground truth, so errors are measured) or a
// live source (HID IMU, mouse; errors unknown).
struct PoseFeed {
    std::string name;
    std::optional<LoadedTrace> trace;
    std::unique_ptr<HidapiTransport> transport;
    std::unique_ptr<PoseSource> source;
    std::unique_ptr<FrameWork> work;
    const PosePredictor* live_predictor = nullptr;  // live sources only: its rejected samples are reported
};

PoseFeed make_feed(const std::string& kind, const ViewFlags& f, Clock& clock, StereoRenderer& renderer,
                   const ViewWindow& window, const Pose& start) {
    PoseFeed feed;
    feed.name = kind;
    if (kind == "trace") {
        feed.trace = load_trace(f.trace);
        feed.name = "trace " + feed.trace->name;
        ReplayWorkConfig config;
        auto work = std::make_unique<ReplayWork>(clock, renderer, feed.trace->trace,
                                                 anchor_trace(feed.trace->trace.samples.front().pose, start), config);
        feed.work = std::move(work);
        return feed;
    }
    std::unique_ptr<PosePredictor> predictor;
    if (kind == "hid") {
        if (!headset_imu_present()) throw InputError("--source hid: no headset IMU found (hidraw)");
        feed.transport = std::make_unique<HidapiTransport>();
        feed.source = std::make_unique<ImuPoseSource>(*feed.transport);
        predictor = make_predictor(default_predictor_model());
    } else {
        feed.source = std::make_unique<MousePoseSource>(window);
        predictor = make_predictor("hold");  // the cursor has no inertia worth extrapolating
    }
    auto work = std::make_unique<LivePoseWork>(clock, renderer, *feed.source, start, std::move(predictor), true);
    feed.live_predictor = &work->predictor();
    feed.work = std::move(work);
    return feed;
}

int64_t loop_duration_ns(const ViewFlags& f, const PoseFeed& feed) {
    if (feed.trace) {
        const auto& samples = feed.trace->trace.samples;
        const double trace_s = 1e-9 * double(samples.back().t_ns - samples.front().t_ns);
        if (f.seconds > trace_s + 1e-9)
            throw InputError(feed.trace->name + ": trace is " + std::to_string(trace_s) + " s long, --seconds asks for more");
        return std::llround((f.seconds > 0.0 ? f.seconds : trace_s) * 1e9);
    }
    return std::llround(f.seconds * 1e9);  // 0: until the window closes
}

nlohmann::json percentile_json(const Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}}; }

int run_view(const ViewFlags& flags) {
    check_flags(flags);
    RendererOptions renderer_options;
    apply_distortion_option(flags.distortion, renderer_options);
    apply_msaa_option(flags.msaa, renderer_options);
    apply_foveation_option(flags.foveation, renderer_options);
    const HmdProfile hmd = resolve_hmd(flags.hmd.empty() ? default_hmd_name() : flags.hmd);
    Scene scene = load_scene_or_default(flags.scene);
    light_if_unlit(scene, flags.scene);
    const Pose start = initial_pose(scene, hmd, flags.scene, std::nullopt);
    if (!flags.report.empty()) ensure_output_dir(std::filesystem::path(flags.report).parent_path().empty()
                                                     ? std::filesystem::path(".")
                                                     : std::filesystem::path(flags.report).parent_path());

    GlfwSession glfw;
    const double fit = window_fit(hmd, glfw.monitor_size());
    const VkExtent2D window_size{uint32_t(std::lround(2.0 * hmd.eye_resolution[0] * fit)),
                                 uint32_t(std::lround(hmd.eye_resolution[1] * fit))};
    ViewWindow window(glfw, window_size, "parallax view: " + hmd.name);
    vk::ContextOptions options = context_options(flags.device);
    options.instance_extensions = glfw.required_instance_extensions();
    options.device_extensions = {VK_KHR_SWAPCHAIN_EXTENSION_NAME};
    vk::VulkanContext ctx(options);
    const VkInstance instance = ctx.instance();
    vk::Handle<VkSurfaceKHR> surface(window.create_surface(instance),
                                     [instance](VkSurfaceKHR s) { vkDestroySurfaceKHR(instance, s, nullptr); });
    Swapchain swapchain(ctx, surface);

    const StereoDecision stereo = decide_stereo_mode(ctx, StereoChoice::Auto);
    renderer_options.stereo = stereo.mode;
    renderer_options.resolution_scale = flags.scale;
    // A window smaller than the panel shows it downscaled anyway, so the governor's scale
    // may shrink the panel passes too; at full size the panel keeps its native pixels.
    renderer_options.panel_follows_scale = fit < 1.0;
    StereoRenderer renderer(ctx, hmd, scene, renderer_options);

    SteadyClock clock;
    const int monitor_hz = glfw.monitor_refresh_hz();
    PresentDisplayConfig display_config;
    display_config.refresh_period_ns = refresh_period_from_hz(monitor_hz, hmd.refresh_hz);
    display_config.photon_latency_ns = std::llround(hmd.photon_latency_ms * 1e6);
    display_config.latch_lead_ns = kLatchLeadNs;
    PresentDisplayClock display(display_config, clock, [&swapchain] { swapchain.present(); });

    PoseFeed feed = make_feed(resolve_source(flags), flags, clock, renderer, window, start);
    PresentingWork work(*feed.work, renderer, swapchain, window);
    BudgetGovernor governor(governor_config(flags.scale));
    // As in replays (runtime/governor_knobs.hpp): the same knobs in the same order.
    GovernorKnobs knobs(renderer, supported_sample_counts(ctx));
    for (QualityKnob* knob : knobs.active()) governor.add_knob(*knob);

    FrameLoopConfig loop_config;
    loop_config.duration_ns = loop_duration_ns(flags, feed);
    loop_config.should_stop = [&window] { return window.should_close(); };
    std::vector<double> present_call_ms;
    // A headset session can run for hours: the records wait on disk (frame_spool.hpp).
    FrameSpool spool;
    loop_config.keep_frames = false;
    loop_config.on_frame = [&](const FrameRecord& record) {
        spool.append(record);
        present_call_ms.push_back(1e-6 * double(display.last_present_call_ns()));
    };
    // As a replay starts (runtime/start_calibration.hpp): the level and the cadence chosen
    // from frames timed before the window's first presented frame.
    const std::vector<CalibrationFrame> calibration =
        calibrate_start(renderer, start, governor, clock, frame_budget_ns(display, loop_config.pacer), {});
    seed_loop(calibration, loop_config);
    FrameLoop loop(clock, display, work, &governor, loop_config);
    FrameLoopResult result = loop.run();
    const double wall_s = 1e-9 * double(result.end_ns - result.start_ns);
    require_silent_validation(ctx);
    result.frames = spool.read_all();
    if (result.frames.empty()) throw InputError("--seconds: too short for one frame");

    const ReplaySummary summary = summarize(result.frames, display.refresh_period_ns());
    const double refresh_hz = 1e9 / double(display.refresh_period_ns());
    const Percentiles present_call = percentiles(present_call_ms);
    std::printf("view: %s on %s, %s, %zu frames in %.1f s (%.1f fps) at %.2f Hz (%s)\n",
                flags.scene.empty() ? ("embedded:" + scene.name).c_str() : flags.scene.c_str(), hmd.name.c_str(),
                feed.name.c_str(), result.frames.size(), wall_s, double(result.frames.size()) / std::max(wall_s, 1e-9),
                refresh_hz, monitor_hz > 0 ? "monitor" : "headset rate, the monitor reports none");
    std::printf("  window %ux%u, swapchain %ux%u, %zu images, device %s\n", window_size.width, window_size.height,
                swapchain.extent().width, swapchain.extent().height, swapchain.image_count(), ctx.device_name().c_str());
    std::printf("  frame time p50 %.1f  p99 %.1f ms, missed %lld (%.1f%%), refreshes without a new frame %.1f%%, "
                "present call p50 %.2f  p99 %.2f ms, phase re-locks %lld\n",
                summary.frame_time_ms.p50, summary.frame_time_ms.p99, static_cast<long long>(summary.missed_frames),
                summary.missed_frame_pct, summary.refreshes_without_new_frame_pct, present_call.p50, present_call.p99,
                static_cast<long long>(display.phase_relocks()));
    std::printf("  start calibrated:");
    for (const CalibrationFrame& f : calibration) std::printf(" level %d %.1f ms", f.level, f.frame_ms);
    std::printf("\n");
    if (flags.report.empty()) return 0;

    ReplayReport report;
    report.mode = "view";
    report.refresh_hz = refresh_hz;
    report.duration_s = wall_s;
    report.hmd = hmd.name;
    report.scene = flags.scene.empty() ? "embedded:" + scene.name : flags.scene;
    report.trace = feed.trace ? feed.trace->name : "";
    report.passes = renderer.pass_names();
    report.refresh_period_ns = display.refresh_period_ns();
    report.governor = result.governor;
    report.cadence = result.cadence;
    report.frames = result.frames;
    report.extra = {{"source", feed.name},
                    {"refresh_from", monitor_hz > 0 ? "monitor" : "headset"},
                    {"refresh_period_ns", display.refresh_period_ns()},
                    {"window", {window_size.width, window_size.height}},
                    {"swapchain", {swapchain.extent().width, swapchain.extent().height}},
                    {"panel_follows_scale", renderer_options.panel_follows_scale},
                    {"distortion", distortion_label(renderer_options)},
                    {"present_call_ms", percentile_json(present_call)},
                    {"phase_relocks", display.phase_relocks()},
                    {"timewarp_rotation_deg", percentile_json(summary.timewarp_deg)},
                    {"predictor_rejected_samples",
                     feed.live_predictor ? feed.live_predictor->rejected_samples() : uint64_t{0}},
                    {"stereo", to_string(stereo.mode)},
                    {"device", ctx.device_name()},
                    {"antialiasing", antialiasing_report(renderer)},
                    {"frame_budget_ms", 1e-6 * double(loop.frame_budget_ns())},
                    {"wall_s", wall_s},
                    {"frames_per_s", double(result.frames.size()) / std::max(wall_s, 1e-9)}};
    OutputFiles files;
    files.add(flags.report, [&](const std::filesystem::path& p) { write_replay_report(p, report); });
    files.commit();
    std::printf("  %s\n", flags.report.c_str());
    return 0;
}

}  // namespace

void register_view_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<ViewFlags>();
    CLI::App* cmd = app.add_subcommand("view", "Show both eyes in a window, paced by the display; poses from the headset, a trace or the mouse");
    cmd->add_option("--scene", flags->scene, "Scene: .gltf, .glb or scene .json (default: the embedded scene)");
    cmd->add_option("--hmd", flags->hmd, "Headset: built-in name or profile .json (default: parallax hmd list)");
    cmd->add_option("--source", flags->source, "auto (headset IMU, else --trace, else mouse), hid, trace or mouse")->capture_default_str();
    cmd->add_option("--trace", flags->trace, "Trace CSV for --source trace (default: the embedded 10 s look-around)");
    cmd->add_option("--seconds", flags->seconds, "Stop after this long (default: when the window closes or the trace ends)");
    cmd->add_option("--scale", flags->scale, "Resolution scale at full quality, (0, 1]; the governor steps down from it")->capture_default_str();
    add_distortion_option(*cmd, flags->distortion);
    add_msaa_option(*cmd, flags->msaa);
    add_foveation_option(*cmd, flags->foveation);
    cmd->add_option("--report", flags->report, "Also write the replay report JSON");
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] { result.exit_code = run_view(*flags); });
}

}  // namespace parallax
