// parallax bench: N offline stereo frames with multiview and with the two-pass fallback,
// in one run so that their ratio is fair; median/p99 frame time and per-pass GPU time.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <glm/gtc/quaternion.hpp>

#include "render/multiview_probe.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/roofline.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/frame/frame_time_plot.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/device_setup.hpp"
#include "runtime/antialiasing_flag.hpp"
#include "runtime/foveation_flag.hpp"
#include "runtime/distortion_flag.hpp"
#include "base/input_error.hpp"
#include "runtime/output_files.hpp"
#include "runtime/scene_setup.hpp"

namespace parallax {
namespace {

struct BenchFlags {
    std::string scene;
    std::string hmd;
    std::optional<std::string> pose;
    int frames = 60;
    float scale = 0.5f;
    std::string json = "out/bench.json";
    bool shadow_per_eye = false;  // the comparison variant: one cascade set per eye
    float per_vertex_beyond = -1.0f;  // < 0: off (every material as it asks)
    uint32_t msaa = 0;  // --msaa; 0: the scene's
    std::string foveation;  // --foveation; empty: the scene's
    std::string distortion = "mesh";  // or per-pixel, or both (adds distortion_comparison)
    uint32_t lens_mesh_cells = kDefaultLensMeshCells;  // 0: the headset's (lens_mesh_cells_for)
    bool roofline = false;  // also measure each pass's bound (render/roofline.hpp)
    bool foveation_comparison = false;  // also time the foveated frame without its cull and split
    std::vector<std::string> forward_ablation;  // names of ForwardAblation bits (measurement only)
    DeviceFlags device;
};

// `--forward-ablation` names (docs/performance.md): each drops or undoes one part of the
// forward pass's work, to measure it. The images are then not the scene's.
const std::map<std::string, uint32_t>& ablation_names() {
    static const std::map<std::string, uint32_t> names{
        {"no-ibl", kAblateIbl},
        {"no-lights", kAblateLights},
        {"no-material-read", kAblateMaterial},
        {"no-shading", kAblateShading},
        {"dynamic-light-loop", kUndoConstantLightLoop},
        {"keep-discard", kUndoNoDiscard},
        {"scene-order", kUndoFrontToBack},
    };
    return names;
}

uint32_t ablation_bits(const std::vector<std::string>& names) {
    uint32_t bits = 0;
    for (const std::string& name : names) {
        const auto it = ablation_names().find(name);
        if (it == ablation_names().end()) {
            std::string known;
            for (const auto& [n, bit] : ablation_names()) known += (known.empty() ? "" : ", ") + n;
            throw InputError("--forward-ablation: unknown '" + name + "' (known: " + known + ")");
        }
        bits |= it->second;
    }
    return bits;
}

double percentile(std::vector<double> values, double p) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const double rank = p * (values.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(rank));
    const size_t hi = std::min(lo + 1, values.size() - 1);
    return values[lo] + (rank - lo) * (values[hi] - values[lo]);
}

// A slow deterministic head turn, so culling and the views change as in use.
Pose frame_pose(const Pose& start, int frame) {
    Pose pose = start;
    const double yaw = 0.2 * std::sin(frame * 0.05);
    pose.orientation = start.orientation * glm::angleAxis(yaw, glm::dvec3(0, 1, 0));
    return pose;
}

struct ModeResult {
    std::vector<double> frame_ms;
    std::map<std::string, std::vector<double>> pass_ms;
    std::vector<double> draw_calls, descriptor_binds, pipeline_binds;
};

ModeResult run_mode(StereoRenderer& renderer, StereoMode mode, const Pose& start, int frames) {
    renderer.set_stereo_mode(mode);
    ModeResult result;
    for (int i = -2; i < frames; ++i) {  // two warm-up frames, not counted
        const auto t0 = std::chrono::steady_clock::now();
        FrameStats stats = renderer.render(frame_pose(start, i));
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (i < 0) continue;
        result.frame_ms.push_back(ms);
        for (const PassTime& p : stats.passes) result.pass_ms[p.pass].push_back(p.gpu_ms);
        result.draw_calls.push_back(stats.draw_calls);
        result.descriptor_binds.push_back(stats.descriptor_binds);
        result.pipeline_binds.push_back(stats.pipeline_binds);
        if ((i + 1) % 10 == 0 || i + 1 == frames)
            std::fprintf(stderr, "\r%s: frame %d/%d (%.1f ms)   ", to_string(mode), i + 1, frames, ms);
    }
    std::fprintf(stderr, "\n");
    return result;
}

// Multiview's frames, then two-pass's, as one frame-time curve against the refresh period.
std::vector<FrameRecord> plot_records(const ModeResult& multiview, const ModeResult& two_pass) {
    std::vector<FrameRecord> records;
    for (const ModeResult* mode : {&multiview, &two_pass})
        for (double ms : mode->frame_ms) {
            FrameRecord r;
            r.index = static_cast<int64_t>(records.size());
            r.frame_ms = ms;
            r.gpu_ms = ms;
            records.push_back(r);
        }
    return records;
}

double pass_ms(const FrameStats& stats, const std::string& pass) {
    for (const PassTime& p : stats.passes)
        if (p.pass == pass) return p.gpu_ms;
    throw std::logic_error("bench: no " + pass + " pass in the frame");
}

// The two panel passes side by side: one renderer each, frames interleaved so that both
// see the same machine load, in the stereo mode `mode`.
nlohmann::json compare_distortion(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                                  RendererOptions options, StereoMode mode, const Pose& start, int frames) {
    options.stereo = mode;
    options.distortion_path = DistortionPath::Mesh;
    StereoRenderer mesh(ctx, hmd, scene, options);
    options.distortion_path = DistortionPath::PerPixel;
    StereoRenderer per_pixel(ctx, hmd, scene, options);
    std::vector<double> mesh_ms, per_pixel_ms;
    for (int i = -2; i < frames; ++i) {
        const Pose pose = frame_pose(start, i);
        const double m = pass_ms(mesh.render(pose), "lens_mesh");
        const double p = pass_ms(per_pixel.render(pose), "distortion");
        if (i < 0) continue;
        mesh_ms.push_back(m);
        per_pixel_ms.push_back(p);
        if ((i + 1) % 10 == 0 || i + 1 == frames)
            std::fprintf(stderr, "\rdistortion comparison: frame %d/%d   ", i + 1, frames);
    }
    std::fprintf(stderr, "\n");
    const double m50 = percentile(mesh_ms, 0.5), p50 = percentile(per_pixel_ms, 0.5);
    return {{"stereo", to_string(mode)},
            {"frames", frames},
            {"panel", {hmd.eye_resolution[0], hmd.eye_resolution[1]}},
            {"lens_mesh_cells", options.lens_mesh_cells},
            {"lens_mesh_gpu_ms", {{"median", m50}, {"p99", percentile(mesh_ms, 0.99)}}},
            {"distortion_gpu_ms", {{"median", p50}, {"p99", percentile(per_pixel_ms, 0.99)}}},
            {"lens_mesh_over_distortion", m50 / std::max(1e-9, p50)}};
}

// A foveated frame as built (the inset's draws culled to its frustum, the lens mesh split
// by region) against the same frame with neither (every draw in the inset, every lens-mesh
// triangle blending both images): one renderer each, frames interleaved, in `mode`.
nlohmann::json compare_foveation(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                                 RendererOptions options, StereoMode mode, const Pose& start, int frames) {
    options.stereo = mode;
    StereoRenderer built(ctx, hmd, scene, options);
    if (!built.foveation()) throw InputError("--foveation-comparison: needs foveation (--foveation fixed)");
    options.inset_cull = false;
    options.lens_mesh_split = false;
    StereoRenderer plain(ctx, hmd, scene, options);
    const std::array<std::string, 2> passes{"lens_mesh", "forward_inset"};
    std::map<std::string, std::array<std::vector<double>, 2>> ms;  // pass (or "frame"): built, plain
    std::array<std::vector<double>, 2> inset_draws;
    for (int i = -2; i < frames; ++i) {
        const Pose pose = frame_pose(start, i);
        const FrameStats a = built.render(pose), b = plain.render(pose);
        if (i < 0) continue;
        for (const std::string& pass : passes) {
            ms[pass][0].push_back(pass_ms(a, pass));
            ms[pass][1].push_back(pass_ms(b, pass));
        }
        ms["frame"][0].push_back(a.gpu_ms);
        ms["frame"][1].push_back(b.gpu_ms);
        inset_draws[0].push_back(a.inset_draws[0]);
        inset_draws[1].push_back(b.inset_draws[0]);
        if ((i + 1) % 10 == 0 || i + 1 == frames)
            std::fprintf(stderr, "\rfoveation comparison: frame %d/%d   ", i + 1, frames);
    }
    std::fprintf(stderr, "\n");
    nlohmann::json out = {{"stereo", to_string(mode)}, {"frames", frames}};
    for (const auto& [name, pair] : ms) {
        const double a = percentile(pair[0], 0.5), b = percentile(pair[1], 0.5);
        out[name + "_gpu_ms"] = {{"culled_and_split", a}, {"unculled_unsplit", b}, {"ratio", a / std::max(1e-9, b)}};
    }
    out["inset_draws_left_eye"] = {{"culled_and_split", percentile(inset_draws[0], 0.5)},
                                   {"unculled_unsplit", percentile(inset_draws[1], 0.5)}};
    const auto regions = *built.lens_region_triangles();
    out["lens_mesh_triangles"] = {{"periphery", regions[0]}, {"band", regions[1]}, {"inset", regions[2]}};
    return out;
}

nlohmann::json summary(const ModeResult& r) {
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : r.pass_ms) passes[name] = percentile(ms, 0.5);
    return {{"median_ms", percentile(r.frame_ms, 0.5)}, {"p99_ms", percentile(r.frame_ms, 0.99)},
            {"frames", r.frame_ms.size()}, {"pass_gpu_ms", passes},
            {"forward_draw_calls", percentile(r.draw_calls, 0.5)},
            {"forward_descriptor_binds", percentile(r.descriptor_binds, 0.5)},
            {"forward_pipeline_binds", percentile(r.pipeline_binds, 0.5)}};
}

nlohmann::json line_json(const FetchLine& line) {
    nlohmann::json measured = nlohmann::json::object();
    for (const auto& [k, ms] : line.measured_ms) measured[std::to_string(k)] = ms;
    return {{"measured_ms", measured}, {"fixed_ms", line.fixed_ms}, {"per_fetch_ms", line.per_fetch_ms}};
}

// The roofline section: the probes, and per pass its bound and its ratio to it (the
// multiview frames' median pass time over the bound; the two-pass frames' beside it).
nlohmann::json roofline_json(const RooflineResult& roofline, const ModeResult& multiview, const ModeResult& two_pass,
                             uint32_t repeats) {
    nlohmann::json probes = nlohmann::json::array();
    for (const FullscreenCosts& c : roofline.fullscreen)
        probes.push_back({{"extent", {c.extent.width, c.extent.height}},
                          {"target_format", c.target == VK_FORMAT_R16G16B16A16_SFLOAT ? "RGBA16F" : "RGBA8"},
                          {"trivial_ms", c.trivial_ms},
                          {"rgba8", line_json(c.rgba8)},
                          {"rgba16f", line_json(c.rgba16f)}});
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [pass, bound] : roofline.bounds) {
        const auto times = multiview.pass_ms.find(pass);
        if (times == multiview.pass_ms.end()) continue;
        const double ms = percentile(times->second, 0.5);
        passes[pass] = {{"construction", bound.construction}, {"bound_ms", bound.bound_ms}, {"pass_ms", ms},
                        {"ratio", ms / bound.bound_ms}};
        if (const auto two = two_pass.pass_ms.find(pass); two != two_pass.pass_ms.end())
            passes[pass]["ratio_two_pass"] = percentile(two->second, 0.5) / bound.bound_ms;
    }
    nlohmann::json unbounded = nlohmann::json::array();
    for (const auto& [pass, ms] : multiview.pass_ms)
        if (!passes.contains(pass)) unbounded.push_back(pass);
    return {{"repeats_per_probe", repeats},
            {"depth_only", {{"extent", {roofline.depth_only.extent.width, roofline.depth_only.extent.height}},
                            {"triangles_per_eye", roofline.depth_only.triangles},
                            {"ms", roofline.depth_only.ms}}},
            {"fullscreen", probes},
            {"passes", passes},
            {"passes_without_bound", unbounded}};
}

void run_bench(const BenchFlags& flags) {
    if (flags.frames < 1) throw InputError("--frames: expected at least 1");
    if (!(flags.scale > 0.0f && flags.scale <= 1.0f)) throw InputError("--scale: expected a value in (0, 1]");
    HmdProfile hmd = resolve_hmd(flags.hmd.empty() ? default_hmd_name() : flags.hmd);
    Scene scene = load_scene_or_default(flags.scene);
    light_if_unlit(scene, flags.scene);
    const Pose start = initial_pose(scene, hmd, flags.scene, flags.pose);

    const bool compare = flags.distortion == "both";
    RendererOptions options;
    apply_distortion_option(compare ? "mesh" : flags.distortion, options);
    if (flags.lens_mesh_cells > 1024)
        throw InputError("--lens-mesh-cells: expected 1 to 1024 cells per axis, or 0 for the headset's");
    // 0 measured once here, not by each of the renderers below.
    options.lens_mesh_cells = flags.lens_mesh_cells != 0 ? flags.lens_mesh_cells : lens_mesh_cells_for(hmd);
    apply_msaa_option(flags.msaa, options);
    apply_foveation_option(flags.foveation, options);
    vk::VulkanContext ctx(context_options(flags.device));
    options.resolution_scale = flags.scale;
    options.shadow_per_eye = flags.shadow_per_eye;
    if (flags.per_vertex_beyond >= 0.0f) options.per_vertex_beyond = flags.per_vertex_beyond;
    options.forward_ablation = ablation_bits(flags.forward_ablation);
    StereoRenderer renderer(ctx, hmd, scene, options);
    const ModeResult multiview = run_mode(renderer, StereoMode::Multiview, start, flags.frames);
    // The bounds right after the multiview frames they are compared with, in the same run.
    const uint32_t repeats = static_cast<uint32_t>(std::clamp(flags.frames, 3, 15));
    std::optional<RooflineResult> roofline;
    if (flags.roofline) {
        std::fprintf(stderr, "roofline: measuring the bounds (%u repeats per probe)\n", repeats);
        roofline = measure_roofline(ctx, renderer.roofline_work(start), repeats);
    }
    const ModeResult two_pass = run_mode(renderer, StereoMode::TwoPass, start, flags.frames);
    nlohmann::json foveation_comparison = nullptr;
    if (flags.foveation_comparison)
        foveation_comparison = compare_foveation(ctx, hmd, scene, options,
                                                 decide_stereo_mode(ctx, StereoChoice::Auto).mode, start, flags.frames);
    nlohmann::json comparison = nullptr;
    if (compare)
        comparison = compare_distortion(ctx, hmd, scene, options, decide_stereo_mode(ctx, StereoChoice::Auto).mode,
                                        start, flags.frames);
    require_silent_validation(ctx);

    nlohmann::json report = {{"scene", scene.name}, {"hmd", hmd.name}, {"device", ctx.device_name()},
                             {"resolution_scale", flags.scale}, {"shadow_per_eye", flags.shadow_per_eye},
                             {"distortion", distortion_label(options)},
                             {"lens_mesh_cells", options.lens_mesh_cells},
                             {"antialiasing", antialiasing_report(renderer)},
                             {"foveation", foveation_report(renderer)},
                             {"forward_ablation", flags.forward_ablation},
                             {"per_vertex_beyond_m", flags.per_vertex_beyond >= 0.0f ? nlohmann::json(flags.per_vertex_beyond) : nlohmann::json(nullptr)},
                             {"render_resolution", {std::lround(hmd.eye_resolution[0] * flags.scale),
                                                    std::lround(hmd.eye_resolution[1] * flags.scale)}},
                             {"multiview", summary(multiview)}, {"two_pass", summary(two_pass)}};
    report["pass_gpu_ms"] = report["multiview"]["pass_gpu_ms"];
    if (compare) report["distortion_comparison"] = comparison;
    if (flags.foveation_comparison) report["foveation_comparison"] = foveation_comparison;
    if (roofline) report["roofline"] = roofline_json(*roofline, multiview, two_pass, repeats);
    const MultiviewProbe probe = probe_multiview(ctx);
    report["multiview_correct_on_device"] = probe.multiview_correct;
    report["multiview_probe_max_difference"] = probe.max_difference;
    report["two_pass_over_multiview"] =
        percentile(two_pass.frame_ms, 0.5) / std::max(1e-9, percentile(multiview.frame_ms, 0.5));
    const std::filesystem::path out = flags.json;
    if (out.has_parent_path()) ensure_output_dir(out.parent_path());
    std::filesystem::path plot = out;
    plot.replace_extension(".png");
    FrameTimePlotOptions plot_options;
    plot_options.refresh_period_ms = 1000.0 / hmd.refresh_hz;
    plot_options.title = "parallax bench: frame time per frame, multiview then two-pass";
    char subtitle[200];
    std::snprintf(subtitle, sizeof subtitle, "%s on %s, scale %.2f; medians: multiview %.1f ms, two-pass %.1f ms",
                  scene.name.c_str(), hmd.name.c_str(), double(flags.scale), percentile(multiview.frame_ms, 0.5),
                  percentile(two_pass.frame_ms, 0.5));
    plot_options.subtitle = subtitle;
    plot_options.scale_panel = false;    // fixed scale
    plot_options.cadence_panel = false;  // no display: frames are timed back to back
    plot_options.markers = {{0.0, "multiview"}, {double(multiview.frame_ms.size()), "two-pass from here"}};
    const std::vector<FrameRecord> records = plot_records(multiview, two_pass);
    OutputFiles files;
    files.add(out, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    files.add(plot, [&](const std::filesystem::path& p) { write_frame_time_plot(p, records, plot_options); });
    files.commit();
    std::printf("multiview median %.2f ms p99 %.2f ms | two-pass median %.2f ms p99 %.2f ms | ratio %.3f\n  %s\n",
                report["multiview"]["median_ms"].get<double>(), report["multiview"]["p99_ms"].get<double>(),
                report["two_pass"]["median_ms"].get<double>(), report["two_pass"]["p99_ms"].get<double>(),
                report["two_pass_over_multiview"].get<double>(), out.c_str());
    std::printf("  %s (frame times: multiview, then two-pass)\n", plot.c_str());
    if (compare)
        std::printf("lens_mesh %.2f ms | distortion (per-pixel) %.2f ms | ratio %.3f (%s, median GPU)\n",
                    comparison["lens_mesh_gpu_ms"]["median"].get<double>(),
                    comparison["distortion_gpu_ms"]["median"].get<double>(),
                    comparison["lens_mesh_over_distortion"].get<double>(), comparison["stereo"].get<std::string>().c_str());
    if (roofline)
        for (const auto& [pass, r] : report["roofline"]["passes"].items())
            std::printf("  roofline %s: %.2f ms, bound %.2f ms (%s), ratio %.2f\n", pass.c_str(),
                        r["pass_ms"].get<double>(), r["bound_ms"].get<double>(),
                        r["construction"].get<std::string>().c_str(), r["ratio"].get<double>());
}

}  // namespace

void register_bench_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<BenchFlags>();
    CLI::App* cmd = app.add_subcommand("bench", "Time N offline stereo frames, multiview vs two-pass, to JSON");
    cmd->add_option("--scene", flags->scene, "Scene (default: the embedded scene)");
    cmd->add_option("--hmd", flags->hmd, "Headset profile (default: the default built-in)");
    cmd->add_option("--pose", flags->pose, "Starting head pose X,Y,Z,QX,QY,QZ,QW");
    cmd->add_option("--frames", flags->frames, "Frames per mode")->capture_default_str();
    cmd->add_option("--scale", flags->scale, "Render-resolution scale")->capture_default_str();
    cmd->add_option("--json", flags->json, "Output JSON file")->capture_default_str();
    cmd->add_option("--per-vertex-beyond", flags->per_vertex_beyond,
                    "Shade instances farther than this many metres per vertex (the governor's shading_rate knob)")
        ->check(CLI::NonNegativeNumber);
    cmd->add_flag("--shadow-per-eye", flags->shadow_per_eye,
                  "One shadow cascade set per eye instead of one shared set (to measure what sharing saves)");
    add_msaa_option(*cmd, flags->msaa);
    add_foveation_option(*cmd, flags->foveation);
    add_distortion_option(*cmd, flags->distortion,
                          "both: also time lens_mesh against distortion, interleaved (distortion_comparison)");
    cmd->add_option("--lens-mesh-cells", flags->lens_mesh_cells,
                    "Lens-mesh cells per axis per eye (to measure cost against density); 0: the headset's, "
                    "the smallest density measured within 0.1 px")
        ->capture_default_str();
    cmd->add_option("--forward-ablation", flags->forward_ablation,
                    "Measurement only: drop or undo parts of the forward pass's work (comma-separated: no-ibl, "
                    "no-lights, no-material-read, no-shading, dynamic-light-loop, keep-discard, scene-order)")
        ->delimiter(',');
    cmd->add_flag("--roofline", flags->roofline,
                  "Also measure each pass's bound on this device (fullscreen, fetches, triangles depth-only) "
                  "and write its ratio to it");
    cmd->add_flag("--foveation-comparison", flags->foveation_comparison,
                  "With foveation: also time the frame without the inset's cull and the lens mesh's split, "
                  "interleaved (foveation_comparison)");
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] {
        run_bench(*flags);
        result.exit_code = 0;
    });
}

}  // namespace parallax
