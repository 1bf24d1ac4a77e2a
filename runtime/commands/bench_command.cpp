// parallax bench: N offline stereo frames with multiview and with the two-pass fallback,
// in one run so that their ratio is fair; median/p99 frame time and per-pass GPU time.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>

#include <glm/gtc/quaternion.hpp>

#include "render/multiview_probe.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/frame/frame_time_plot.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/device_setup.hpp"
#include "runtime/distortion_flag.hpp"
#include "runtime/input_error.hpp"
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
    std::string distortion = "mesh";  // or per-pixel, or both (adds distortion_comparison)
    uint32_t lens_mesh_cells = kDefaultLensMeshCells;
    DeviceFlags device;
};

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
    auto panel_ms = [](const FrameStats& stats, const std::string& pass) {
        for (const PassTime& p : stats.passes)
            if (p.pass == pass) return p.gpu_ms;
        throw std::logic_error("bench: no " + pass + " pass in the frame");
    };
    for (int i = -2; i < frames; ++i) {
        const Pose pose = frame_pose(start, i);
        const double m = panel_ms(mesh.render(pose), "lens_mesh");
        const double p = panel_ms(per_pixel.render(pose), "distortion");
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

nlohmann::json summary(const ModeResult& r) {
    nlohmann::json passes = nlohmann::json::object();
    for (const auto& [name, ms] : r.pass_ms) passes[name] = percentile(ms, 0.5);
    return {{"median_ms", percentile(r.frame_ms, 0.5)}, {"p99_ms", percentile(r.frame_ms, 0.99)},
            {"frames", r.frame_ms.size()}, {"pass_gpu_ms", passes}};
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
    if (flags.lens_mesh_cells < 1 || flags.lens_mesh_cells > 1024)
        throw InputError("--lens-mesh-cells: expected 1 to 1024 cells per axis");
    options.lens_mesh_cells = flags.lens_mesh_cells;
    vk::VulkanContext ctx(context_options(flags.device));
    options.resolution_scale = flags.scale;
    options.shadow_per_eye = flags.shadow_per_eye;
    if (flags.per_vertex_beyond >= 0.0f) options.per_vertex_beyond = flags.per_vertex_beyond;
    StereoRenderer renderer(ctx, hmd, scene, options);
    const ModeResult multiview = run_mode(renderer, StereoMode::Multiview, start, flags.frames);
    const ModeResult two_pass = run_mode(renderer, StereoMode::TwoPass, start, flags.frames);
    nlohmann::json comparison = nullptr;
    if (compare)
        comparison = compare_distortion(ctx, hmd, scene, options, decide_stereo_mode(ctx, StereoChoice::Auto).mode,
                                        start, flags.frames);
    require_silent_validation(ctx);

    nlohmann::json report = {{"scene", scene.name}, {"hmd", hmd.name}, {"device", ctx.device_name()},
                             {"resolution_scale", flags.scale}, {"shadow_per_eye", flags.shadow_per_eye},
                             {"distortion", distortion_label(options)},
                             {"per_vertex_beyond_m", flags.per_vertex_beyond >= 0.0f ? nlohmann::json(flags.per_vertex_beyond) : nlohmann::json(nullptr)},
                             {"render_resolution", {std::lround(hmd.eye_resolution[0] * flags.scale),
                                                    std::lround(hmd.eye_resolution[1] * flags.scale)}},
                             {"multiview", summary(multiview)}, {"two_pass", summary(two_pass)}};
    report["pass_gpu_ms"] = report["multiview"]["pass_gpu_ms"];
    if (compare) report["distortion_comparison"] = comparison;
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
    add_distortion_option(*cmd, flags->distortion,
                          "both: also time lens_mesh against distortion, interleaved (distortion_comparison)");
    cmd->add_option("--lens-mesh-cells", flags->lens_mesh_cells,
                    "Lens-mesh cells per axis per eye (to measure cost against density)")
        ->capture_default_str();
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] {
        run_bench(*flags);
        result.exit_code = 0;
    });
}

}  // namespace parallax
