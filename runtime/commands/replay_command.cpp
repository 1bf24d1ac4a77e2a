// parallax replay: the frame loop end to end. A head-motion trace plays back on the loop's
// clock, the renderer draws each frame for the predicted pose and timewarps it to the
// newest one, a simulated display (the headset's refresh and photon latency) shows it, and
// the report says how often it missed and how far the shown pose was from the true one.
// Plain `parallax` (no arguments) runs the default replay into out/replay/.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>

#include "render/image/image_io.hpp"
#include "render/multiview_probe.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/contact_sheet.hpp"
#include "runtime/device_setup.hpp"
#include "runtime/antialiasing_flag.hpp"
#include "runtime/foveation_flag.hpp"
#include "runtime/distortion_flag.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/shading_rate_knob.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_loop.hpp"
#include "runtime/frame/frame_time_plot.hpp"
#include "runtime/frame/replay_report.hpp"
#include "runtime/frame/simulated_display.hpp"
#include "runtime/frame/trace_event_timeline.hpp"
#include "base/input_error.hpp"
#include "runtime/output_files.hpp"
#include "runtime/replay_quality.hpp"
#include "runtime/replay_session.hpp"
#include "runtime/replay_work.hpp"
#include "runtime/scene_setup.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_synth.hpp"

namespace parallax {
namespace {

// The embedded default trace: synthesized, not read from disk, so a fresh clone without
// ../shared (or replays/) still runs. 10 s keeps the first command of the README short.
constexpr const char* kDefaultTraceName = "embedded:look-around(seed 4, 10 s, 120 Hz)";
SynthOptions default_trace_options() {
    SynthOptions o;
    o.kind = "look-around";
    o.seconds = 10.0;
    o.rate_hz = 120.0;
    o.seed = 4;
    o.noise_deg = 0.0;
    o.noise_mm = 0.0;
    return o;
}

constexpr int kMaxQualityCaptures = 400;
constexpr int kThumbnailWidth = 320;  // both eyes side by side
constexpr int kSheetColumns = 5;

struct ReplayFlags {
    ReplaySpec spec;
    bool realtime = false;
    std::string frames;
    double frames_every_s = 0.5;
    std::string report;
    std::string plot;
    std::string timeline;
    std::string contact_sheet;
    bool quiet = false;
    bool quality_error = false;  // --quality-error: the captured frames against full quality
    std::string measure_curves;  // --measure-curves FILE: instead of a run, the governor's curves
    CurveProbeOptions curve_probe;
    DeviceFlags device;
};

}  // namespace

LoadedTrace load_trace(const std::string& path) {
    if (path.empty()) return {synthesize_trace(default_trace_options()), kDefaultTraceName};
    Trace trace = read_trace_file(path);
    if (trace.samples.size() < 2) throw InputError(path + ": a replay needs at least two samples");
    return {std::move(trace), path};
}

namespace {

// As --pose takes it: X, Y, Z, QX, QY, QZ, QW.
nlohmann::json pose_json(const Pose& p) {
    return {p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w};
}

void check_flags(const ReplayFlags& f) {
    if (f.realtime && f.spec.offline) throw InputError("--realtime and --offline exclude each other");
    check_replay_spec(f.spec);
    if (!(f.frames_every_s > 0.0)) throw InputError("--frames-every: expected a positive interval in seconds");
    if (f.quality_error && f.spec.panel != "native")
        throw InputError("--quality-error: compares native panels (not with --panel " + f.spec.panel + ")");
    if (f.measure_curves.empty() && f.report.empty()) throw InputError("--report: required (or --measure-curves FILE)");
    if (!f.measure_curves.empty()) {
        if (!f.report.empty() || !f.frames.empty() || f.quality_error || !f.plot.empty() || !f.timeline.empty())
            throw InputError("--measure-curves: measures instead of running the replay (no --report, --frames, "
                             "--plot, --timeline or --quality-error)");
        if (!f.spec.curves.empty()) throw InputError("--measure-curves: measures curves; --curves reads them");
        if (f.spec.no_governor || f.spec.offline)
            throw InputError("--measure-curves: the governor's curves need the governor (not --no-governor or --offline)");
        if (f.spec.panel != "native") throw InputError("--measure-curves: errors on native panels (not --panel follow-scale)");
        if (f.curve_probe.poses < 1) throw InputError("--curve-poses: expected at least 1");
        if (f.curve_probe.frames < 1) throw InputError("--curve-frames: expected at least 1");
    }
}

void ensure_parent(const std::filesystem::path& file) {
    if (!file.empty() && file.has_parent_path()) ensure_output_dir(file.parent_path());
}

// `--measure-curves FILE`: every governor knob's curve on the replay's own renderer, the
// whole file written at once (docs/frame-loop.md, "Measured curves").
void measure_curves(const ReplayFlags& flags) {
    check_flags(flags);
    ReplayInputs inputs = load_replay_inputs(flags.spec);
    const std::filesystem::path file = flags.measure_curves;
    vk::VulkanContext ctx(context_options(flags.device));
    ReplaySession session(ctx, std::move(inputs));
    const GovernorCurves curves = session.measure_curves(flags.curve_probe, [&flags](const std::string& line) {
        if (!flags.quiet) std::fprintf(stderr, "curves: %s\n", line.c_str());
    });
    ensure_parent(file);
    save_governor_curves(file, curves);
    std::printf("governor curves of %s on %s at scale %.3g (%zu knobs)\n  %s\n", curves.scene.c_str(),
                curves.hmd.c_str(), curves.scale, curves.knobs.size(), file.c_str());
}

// The frames timed before a realtime loop (runtime/start_calibration.hpp): the governor's
// start, and the pacer's first estimate.
nlohmann::json calibration_json(bool calibrated, const std::vector<CalibrationFrame>& frames) {
    nlohmann::json steps = nlohmann::json::array();
    for (const CalibrationFrame& f : frames)
        steps.push_back({{"level", f.level}, {"resolution_scale", f.resolution_scale}, {"frame_ms", f.frame_ms}});
    return {{"calibrated", calibrated}, {"frames", std::move(steps)}};
}

// What the report says about the governor: offline never consults it (its decisions would
// depend on measured time and break identical images), so there it is off, and says why.
std::string governor_note(const ReplaySpec& s) {
    if (s.no_governor) return "off (--no-governor): fixed scale";
    if (s.offline) return "off: --offline keeps full quality (--scale) so every run renders identical images";
    return "on";
}

// Which ladder the governor walked, and its rungs (resolution index, each knob's level).
nlohmann::json ladder_json(const ReplaySpec& spec, const ReplayLoopRun& run) {
    return {{"order", run.ladder_by_trade ? "measured trade" : "fixed"},
            {"curves", spec.curves.empty() ? nlohmann::json(nullptr) : nlohmann::json(spec.curves)},
            {"rungs", run.ladder}};
}

// Panel PNGs go to a hidden staging folder while the loop runs (holding native panels in
// memory for a whole replay would take gigabytes) and are renamed into place with the
// other outputs, so a failed run leaves nothing behind.
class FrameStore {
public:
    FrameStore(std::filesystem::path dir, bool save_panels) : dir_(std::move(dir)), save_panels_(save_panels) {
        if (save_panels_) {
            staging_ = dir_ / (".replay-staging-" + std::to_string(::getpid()));
            ensure_output_dir(staging_);
        }
    }
    ~FrameStore() {
        std::error_code ignored;
        if (!staging_.empty()) std::filesystem::remove_all(staging_, ignored);
    }
    FrameStore(const FrameStore&) = delete;
    FrameStore& operator=(const FrameStore&) = delete;

    void capture(int64_t index, const StereoImages& images) {
        const uint32_t w = images.panel_width, h = images.panel_height;
        std::vector<uint8_t> both(size_t(2 * w) * h * 4);
        for (uint32_t y = 0; y < h; ++y)
            for (int eye = 0; eye < 2; ++eye)
                std::copy_n(images.panel[eye].begin() + size_t(y) * w * 4, size_t(w) * 4,
                            both.begin() + (size_t(y) * 2 * w + eye * w) * 4);
        thumbnails_.push_back(make_thumbnail(index, 2 * w, h, both.data(), kThumbnailWidth));
        if (!save_panels_) return;
        const char* names[2] = {"left", "right"};
        for (int eye = 0; eye < 2; ++eye) {
            char file[64];
            std::snprintf(file, sizeof file, "frame_%06lld_%s.png", static_cast<long long>(index), names[eye]);
            write_png_rgba8(staging_ / file, w, h, images.panel[eye].data());
            staged_.push_back(file);
        }
    }

    // Captions: each thumbnail's frame index and when it was shown, from the loop's start.
    ContactSheetText sheet_text(std::string title, const std::vector<FrameRecord>& frames, int64_t start_ns) const {
        ContactSheetText text{std::move(title), {}};
        for (const Thumbnail& t : thumbnails_) {
            char caption[64];
            const auto it = std::find_if(frames.begin(), frames.end(), [&](const FrameRecord& f) { return f.index == t.frame; });
            if (it == frames.end())
                std::snprintf(caption, sizeof caption, "frame %lld", static_cast<long long>(t.frame));
            else
                std::snprintf(caption, sizeof caption, "frame %lld, shown at %.2f s", static_cast<long long>(t.frame),
                              1e-9 * double(it->display_ns - start_ns));
            text.captions.push_back(caption);
        }
        return text;
    }

    void add_outputs(OutputFiles& files, const std::filesystem::path& sheet_path, ContactSheetText text) const {
        for (const std::string& name : staged_) {
            const std::filesystem::path from = staging_ / name;
            files.add(dir_ / name, [from](const std::filesystem::path& tmp) { std::filesystem::rename(from, tmp); });
        }
        if (sheet_path.empty() || thumbnails_.empty()) return;
        files.add(sheet_path, [this, text = std::move(text)](const std::filesystem::path& tmp) {
            const ContactSheet sheet = make_contact_sheet(thumbnails_, kSheetColumns, text);
            write_png_rgba8(tmp, sheet.width, sheet.height, sheet.rgba.data());
        });
    }
    size_t panel_files() const { return staged_.size(); }

private:
    std::filesystem::path dir_;
    bool save_panels_;
    std::filesystem::path staging_;
    std::vector<std::string> staged_;
    std::vector<Thumbnail> thumbnails_;
};

// One line on stderr, rewritten in place on a terminal, every few seconds otherwise (logs).
class Progress {
public:
    explicit Progress(bool quiet) : quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}
    void frame(const FrameRecord& r) {
        if (quiet_) return;
        misses_ += r.missed ? 1 : 0;
        const auto now = std::chrono::steady_clock::now();
        if (now - last_ < (tty_ ? std::chrono::milliseconds(100) : std::chrono::milliseconds(5000))) return;
        last_ = now;
        std::fprintf(stderr, "%sreplay: %lld frames, frame time %.1f ms, scale %.2f, %lld missed%s",
                     tty_ ? "\r" : "", static_cast<long long>(r.index + 1), r.frame_ms, r.resolution_scale,
                     static_cast<long long>(misses_), tty_ ? "   " : "\n");
        printed_ = true;
    }
    void finish() {
        if (printed_ && tty_) std::fprintf(stderr, "\n");
    }

private:
    bool quiet_;
    bool tty_;
    bool printed_ = false;
    int64_t misses_ = 0;
    std::chrono::steady_clock::time_point last_{};
};

struct ReplayOutputs {
    std::filesystem::path report;
    std::filesystem::path plot;
    std::filesystem::path timeline;
    std::filesystem::path contact_sheet;
    std::filesystem::path frames_dir;  // panel PNGs; empty: none
};

struct ReplayRun {
    ReplayReport report;
    ReplaySummary summary;
    size_t panel_files = 0;
};


nlohmann::json percentile_json(const Percentiles& p) { return {{"p50", p.p50}, {"p99", p.p99}}; }

// The resolution scale the run ended at, as a summary of where the governor settled:
// the median over the last quarter of the frames (the last level can be a brief probe).
double settled_scale(const std::vector<FrameRecord>& frames) {
    std::vector<double> tail;
    const size_t count = std::max<size_t>(1, frames.size() / 4);
    for (size_t i = frames.size() - std::min(count, frames.size()); i < frames.size(); ++i)
        tail.push_back(frames[i].resolution_scale);
    return percentiles(tail).p50;
}

ReplayRun run_replay(const ReplayFlags& flags, const ReplayOutputs& out) {
    check_flags(flags);
    ReplayInputs inputs = load_replay_inputs(flags.spec);  // every input checked before the device starts
    // The quality probe holds every captured panel pair until the run ends (about 10 MB at
    // vive-90's native panel): an hour at the default interval would be tens of gigabytes.
    if (flags.quality_error && inputs.seconds / flags.frames_every_s > kMaxQualityCaptures)
        throw InputError("--quality-error: " + std::to_string(std::lround(inputs.seconds / flags.frames_every_s)) +
                         " captures would be held in memory (at most " + std::to_string(kMaxQualityCaptures) +
                         "); use a longer --frames-every or fewer --seconds");
    vk::VulkanContext ctx(context_options(flags.device));
    ReplaySession session(ctx, std::move(inputs));
    for (const auto* p : {&out.report, &out.plot, &out.timeline, &out.contact_sheet}) ensure_parent(*p);
    if (!out.frames_dir.empty()) ensure_output_dir(out.frames_dir);
    const ReplaySpec& spec = session.spec();
    const HmdProfile& hmd = session.hmd();
    StereoRenderer& renderer = session.renderer();
    const double refresh_hz = session.refresh_hz();
    FrameStore store(out.frames_dir, !out.frames_dir.empty());
    ReplaySession::Hooks hooks;
    ReplayQualityProbe quality;
    const bool store_frames = !out.frames_dir.empty() || !out.contact_sheet.empty();
    if (store_frames || flags.quality_error) {
        hooks.capture = [&store, &quality, &flags, store_frames](const CapturedFrame& frame) {
            if (store_frames) store.capture(frame.index, frame.images);
            if (flags.quality_error) quality.capture(frame);
        };
        hooks.capture_interval_ns = std::llround(flags.frames_every_s * 1e9);
    }
    Progress progress(flags.quiet);
    hooks.on_frame = [&progress](const FrameRecord& r) { progress.frame(r); };
    const ReplayLoopRun loop_run = session.run(hooks);
    const FrameLoopResult& result = loop_run.result;
    const double wall_s = loop_run.wall_s;
    progress.finish();
    std::vector<QualitySample> quality_samples;
    if (flags.quality_error) {
        if (!flags.quiet)
            std::fprintf(stderr, "replay: %zu captured frames again at full quality\n", quality.captured());
        quality_samples = quality.measure(session, result.frames);
    }
    require_silent_validation(ctx);

    ReplayRun run;
    ReplayReport& report = run.report;
    report.mode = spec.offline ? "offline" : "realtime";
    report.refresh_hz = refresh_hz;
    report.duration_s = session.seconds();
    report.hmd = hmd.name;
    report.scene = session.scene_label();
    report.trace = session.trace_name();
    report.passes = renderer.pass_names();
    report.refresh_period_ns = result.refresh_period_ns;
    report.governor = result.governor;
    report.cadence = result.cadence;
    report.frames = result.frames;
    run.summary = summarize(result.frames, result.refresh_period_ns);
    const Percentiles refresh_error = percentiles(loop_run.refresh_display_error_deg);
    report.extra = {{"governor_enabled", session.governor_acts()},
                    {"governor_note", governor_note(spec)},
                    {"panel", spec.panel},
                    {"panel_extent_last_frame", {renderer.panel_extent().width, renderer.panel_extent().height}},
                    {"divisor_lock", session.divisor_lock_acts()},
                    {"locked_margin", spec.locked_margin},
                    {"refresh_display_error_deg", percentile_json(refresh_error)},
                    {"gpu_timestamp_calibration", renderer.gpu_timestamp_calibration()},
                    {"timewarp", !spec.no_timewarp},
                    {"timewarp_rotation_deg", percentile_json(run.summary.timewarp_deg)},
                    {"predictor", loop_run.predictor},
                    {"stereo", to_string(session.stereo().mode)},
                    {"stereo_reason", session.stereo().reason},
                    {"device", ctx.device_name()},
                    {"antialiasing", antialiasing_report(renderer)},
                    {"foveation", foveation_report(renderer)},
                    {"eye_resolution", {hmd.eye_resolution[0], hmd.eye_resolution[1]}},
                    {"start_pose", pose_json(session.start_pose())},
                    {"full_quality_scale", spec.scale},
                    {"settled_resolution_scale", settled_scale(result.frames)},
                    {"frame_budget_ms", 1e-6 * double(loop_run.frame_budget_ns)},
                    {"pass_gpu_ms", loop_run.mean_pass_gpu_ms},
                    {"wall_s", wall_s},
                    {"frames_per_s", double(result.frames.size()) / std::max(wall_s, 1e-9)},
                    {"governor_ladder", ladder_json(spec, loop_run)},
                    {"start_calibration", calibration_json(session.start_calibration_acts(), loop_run.calibration)}};
    if (flags.quality_error) report.extra["quality_error"] = quality_json(quality_samples);

    OutputFiles files;
    files.add(out.report, [&](const std::filesystem::path& p) { write_replay_report(p, report); });
    if (!out.plot.empty()) {
        FrameTimePlotOptions plot;
        plot.refresh_period_ms = 1e-6 * double(result.refresh_period_ns);
        plot.budget_ms = 1e-6 * double(loop_run.frame_budget_ns);
        plot.title = "parallax replay (" + report.mode + "): " + hmd.name + " at " + std::to_string(std::lround(refresh_hz)) +
                     " Hz, panel " + spec.panel + ", divisor lock " + (session.divisor_lock_acts() ? "on" : "off");
        char subtitle[240];
        std::snprintf(subtitle, sizeof subtitle,
                      "%zu frames, %.1f fps; missed %.1f%% of frames; refreshes without a new frame %.1f%% "
                      "(irregular %.1f%%)",
                      result.frames.size(), double(result.frames.size()) / std::max(wall_s, 1e-9),
                      run.summary.missed_frame_pct, run.summary.refreshes_without_new_frame_pct,
                      run.summary.irregular_repeat_pct);
        plot.subtitle = subtitle;
        files.add(out.plot, [&, plot](const std::filesystem::path& p) { write_frame_time_plot(p, result.frames, plot); });
    }
    if (!out.timeline.empty())
        files.add(out.timeline, [&](const std::filesystem::path& p) {
            const nlohmann::json info{{"panel", spec.panel},
                                      {"hmd", hmd.name},
                                      {"missed_frame_pct", run.summary.missed_frame_pct},
                                      {"refreshes_without_new_frame_pct", run.summary.refreshes_without_new_frame_pct},
                                      {"irregular_repeat_pct", run.summary.irregular_repeat_pct},
                                      {"divisor_lock", session.divisor_lock_acts()}};
            write_trace_timeline(p, result.frames, result.start_ns, result.refresh_period_ns, info);
        });
    char sheet_title[200];
    std::snprintf(sheet_title, sizeof sheet_title, "parallax replay (%s), %s: left | right panels, first frame shown every %.2f s",
                  report.mode.c_str(), hmd.name.c_str(), flags.frames_every_s);
    store.add_outputs(files, out.contact_sheet, store.sheet_text(sheet_title, result.frames, result.start_ns));
    files.commit();
    run.panel_files = store.panel_files();
    return run;
}

void print_summary(const ReplayRun& run) {
    const ReplayReport& r = run.report;
    const ReplaySummary& s = run.summary;
    const nlohmann::json& x = r.extra;
    std::printf("%s replay: %s on %s at %.0f Hz, trace %s\n", r.mode.c_str(), r.scene.c_str(), r.hmd.c_str(),
                r.refresh_hz, r.trace.c_str());
    std::printf("  %zu frames in %.1f s (%.1f fps), device %s, %s, panel %s, governor %s, timewarp %s, divisor lock %s\n",
                r.frames.size(), x["wall_s"].get<double>(), x["frames_per_s"].get<double>(),
                x["device"].get<std::string>().c_str(), x["stereo"].get<std::string>().c_str(),
                x["panel"].get<std::string>().c_str(), x["governor_enabled"].get<bool>() ? "on" : "off",
                x["timewarp"].get<bool>() ? "on" : "off", x["divisor_lock"].get<bool>() ? "on" : "off");
    std::printf("  frame time      p50 %.1f  p99 %.1f  max %.1f ms (budget %.1f ms)\n", s.frame_time_ms.p50,
                s.frame_time_ms.p99, s.frame_time_ms.max, x["frame_budget_ms"].get<double>());
    std::printf("  missed frames   %lld (%.1f%%)\n", static_cast<long long>(s.missed_frames), s.missed_frame_pct);
    std::string divisors;
    for (const auto& [divisor, count] : s.frames_per_divisor)
        divisors += (divisors.empty() ? "" : ", ") + std::string("1/") + std::to_string(divisor) + ": " +
                    std::to_string(count);
    std::printf("  refreshes without a new frame %lld of %lld (%.1f%%; irregular %.1f%%), frames per divisor %s\n",
                static_cast<long long>(s.refreshes_without_new_frame), static_cast<long long>(s.refreshes),
                s.refreshes_without_new_frame_pct, s.irregular_repeat_pct, divisors.c_str());
    const nlohmann::json& start = x["start_calibration"];
    if (!start["frames"].empty()) {
        std::string steps;
        for (const nlohmann::json& f : start["frames"]) {
            char step[64];
            std::snprintf(step, sizeof step, "%slevel %d %.1f ms", steps.empty() ? "" : ", ", f["level"].get<int>(),
                          f["frame_ms"].get<double>());
            steps += step;
        }
        std::printf("  start %s: %s\n", start["calibrated"].get<bool>() ? "calibrated" : "measured", steps.c_str());
    }
    std::printf("  motion-to-photon p50 %.1f  p99 %.1f ms\n", s.motion_to_photon_ms.p50, s.motion_to_photon_ms.p99);
    std::printf("  prediction error p50 %.2f  p99 %.2f deg\n", s.prediction_error_deg.p50, s.prediction_error_deg.p99);
    std::printf("  display error    p50 %.2f  p99 %.2f deg (after timewarp)\n", s.display_error_deg.p50,
                s.display_error_deg.p99);
    const nlohmann::json& per_refresh = x["refresh_display_error_deg"];
    std::printf("  per refresh      p50 %.2f  p99 %.2f deg (every refresh, repeats included)\n",
                per_refresh["p50"].is_number() ? per_refresh["p50"].get<double>() : NAN,
                per_refresh["p99"].is_number() ? per_refresh["p99"].get<double>() : NAN);
    std::printf("  resolution scale settled at %.2f (%zu governor changes)\n",
                x["settled_resolution_scale"].get<double>(), r.governor.size() > 0 ? r.governor.size() - 1 : 0);
}

void print_outputs(const ReplayOutputs& out, const ReplayRun& run) {
    for (const auto* p : {&out.report, &out.plot, &out.timeline, &out.contact_sheet})
        if (!p->empty()) std::printf("  %s\n", p->c_str());
    if (!out.frames_dir.empty()) std::printf("  %s/ (%zu panel PNGs)\n", out.frames_dir.c_str(), run.panel_files);
}

}  // namespace

void register_replay_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<ReplayFlags>();
    CLI::App* cmd = app.add_subcommand("replay", "Replay a head-motion trace through the frame loop; report misses, latency, pose error");
    cmd->add_option("--scene", flags->spec.scene, "Scene: .gltf, .glb or scene .json (default: the embedded scene)");
    cmd->add_option("--trace", flags->spec.trace, "Trace CSV (default: an embedded 10 s synthetic look-around)");
    cmd->add_option("--pose", flags->spec.pose,
                    "Where the trace starts, X,Y,Z,QX,QY,QZ,QW (its first sample here, the rest relative to it; default: framed for the scene)");
    cmd->add_option("--hmd", flags->spec.hmd, "Headset: built-in name or profile .json (default: parallax hmd list)");
    cmd->add_option("--rate", flags->spec.rate, "Display refresh rate, Hz (default: the headset's)");
    cmd->add_flag("--realtime", flags->realtime, "Pace against real time and a simulated display (default)");
    cmd->add_flag("--offline", flags->spec.offline, "One frame per refresh at fixed display times, as fast as possible: identical images every run");
    cmd->add_option("--seconds", flags->spec.seconds, "How much of the trace to replay (default: all of it)");
    cmd->add_option("--frames", flags->frames, "Save panel PNGs of captured frames and contact_sheet.png into this folder");
    cmd->add_option("--frames-every", flags->frames_every_s, "Capture the first frame shown in every interval of this many seconds")->capture_default_str();
    cmd->add_flag("--no-governor", flags->spec.no_governor, "Fixed resolution scale (--scale) instead of the budget governor");
    cmd->add_flag("--no-timewarp", flags->spec.no_timewarp, "Composite with the render pose: no late re-projection");
    cmd->add_flag("--no-divisor-lock", flags->spec.no_divisor_lock,
                  "Never lock to 1/2, 1/3 ... of the refresh when the quality floor misses refreshes");
    cmd->add_option("--locked-margin", flags->spec.locked_margin,
                    "Under a divisor lock: cap (a frame starts with the whole margin cap: no tail frame misses its "
                    "slot) or learned (the margin its spread asks for: a younger pose, a miss now and then)")
        ->check(CLI::IsMember({"cap", "learned"}))
        ->capture_default_str();
    cmd->add_flag("--no-start-calibration", flags->spec.no_start_calibration,
                  "Start the governor at full quality instead of the level calibration frames choose before the clock runs");
    cmd->add_option("--panel", flags->spec.panel,
                    "native: panel passes at native panel pixels (a headset); follow-scale: they shrink with the governor")
        ->check(CLI::IsMember({"native", "follow-scale"}))
        ->capture_default_str();
    cmd->add_option("--scale", flags->spec.scale, "Resolution scale at full quality, (0, 1]; the governor steps down from it")->capture_default_str();
    cmd->add_option("--predictor", flags->spec.predictor, "Pose predictor model (default: parallax predict's default)");
    cmd->add_option("--stereo", flags->spec.stereo, "auto, multiview or two-pass")->capture_default_str();
    cmd->add_option("--curves", flags->spec.curves,
                    "The governor's measured curves for this scene, headset and --scale (replays/curves/; "
                    "--measure-curves): its ladder is planned by the measured trade");
    cmd->add_option("--measure-curves", flags->measure_curves,
                    "Instead of the replay: measure every governor knob's curve (and the resolution's) on this "
                    "replay's renderer at poses along the trace and write the curves file");
    cmd->add_option("--curve-poses", flags->curve_probe.poses, "With --measure-curves: poses along the trace")
        ->capture_default_str();
    cmd->add_option("--curve-frames", flags->curve_probe.frames,
                    "With --measure-curves: frames per pose and level (their median GPU time)")
        ->capture_default_str();
    cmd->add_option("--ladder", flags->spec.ladder,
                    "trade (the default with --curves) or fixed (the fixed order, even with --curves: the comparison)");
    cmd->add_flag("--quality-error", flags->quality_error,
                  "Render each frame captured every --frames-every seconds again at full quality after the run and "
                  "report the panel RMSE against it (quality_error)");
    add_distortion_option(*cmd, flags->spec.distortion);
    add_msaa_option(*cmd, flags->spec.msaa);
    add_foveation_option(*cmd, flags->spec.foveation);
    cmd->add_option("--report", flags->report, "Report JSON file (required unless --measure-curves)");
    cmd->add_option("--plot", flags->plot, "Also write a frame-time plot PNG");
    cmd->add_option("--timeline", flags->timeline, "Also write a Chrome trace-event timeline JSON (Perfetto, chrome://tracing)");
    cmd->add_flag("--quiet", flags->quiet, "No progress line on stderr");
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] {
        if (!flags->measure_curves.empty()) {
            measure_curves(*flags);
            result.exit_code = 0;
            return;
        }
        ReplayOutputs out;
        out.report = flags->report;
        out.plot = flags->plot;
        out.timeline = flags->timeline;
        if (!flags->frames.empty()) {
            out.frames_dir = flags->frames;
            out.contact_sheet = out.frames_dir / "contact_sheet.png";
        }
        const ReplayRun run = run_replay(*flags, out);
        print_summary(run);
        print_outputs(out, run);
        result.exit_code = 0;
    });
}

void register_default_replay_options(CLI::App& app, DefaultReplayOptions& options) {
    app.add_option("--panel", options.panel,
                   "With no command: native (default) or follow-scale panel passes for the default replay")
        ->check(CLI::IsMember({"native", "follow-scale"}));
    app.add_flag("--no-divisor-lock", options.no_divisor_lock, "With no command: never lock to a divisor of the refresh");
}

void run_default_replay(const DefaultReplayOptions& options, CommandResult& result) {
    ReplayFlags flags;
    flags.spec.panel = options.panel;
    flags.spec.no_divisor_lock = options.no_divisor_lock;
    const std::filesystem::path dir = "out/replay";
    ReplayOutputs out;
    out.report = dir / "report.json";
    out.plot = dir / "frame_time.png";
    out.timeline = dir / "timeline.json";
    out.contact_sheet = dir / "contact_sheet.png";
    std::printf("parallax: no command given, so a %.0f s realtime replay of the embedded scene and trace on %s\n"
                "at %s panel pixels, writing into %s/ (see parallax --help for the commands)\n",
                default_trace_options().seconds, default_hmd_name(), flags.spec.panel.c_str(), dir.c_str());
    std::fflush(stdout);
    const ReplayRun run = run_replay(flags, out);
    print_summary(run);
    std::printf("files:\n");
    print_outputs(out, run);
    result.exit_code = 0;
}

}  // namespace parallax
