// parallax render: one stereo frame for one head pose, written as panel PNGs (and
// HDR EXRs), with a report of the passes that ran and their GPU times.
#include <cstdio>
#include <memory>
#include <optional>

#include "render/image/image_io.hpp"
#include "render/multiview_probe.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"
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

struct RenderFlags {
    std::string scene;
    std::string hmd;
    std::optional<std::string> pose;
    std::string out = "out/render";
    std::string report;
    bool hdr = false;
    bool no_distortion = false;
    std::string distortion = "mesh";
    uint32_t msaa = 0;  // 0: the scene's
    std::string foveation;  // --foveation; empty: the scene's
    float scale = 1.0f;
    std::string stereo = "auto";
    DeviceFlags device;
};

nlohmann::json frame_report(const FrameStats& stats, const StereoRenderer& renderer, const Scene& scene,
                            const vk::VulkanContext& ctx, const StereoDecision& stereo) {
    nlohmann::json passes = nlohmann::json::array();
    nlohmann::json pass_ms = nlohmann::json::object();
    for (const PassTime& p : stats.passes) {
        passes.push_back(p.pass);
        pass_ms[p.pass] = p.gpu_ms;
    }
    nlohmann::json setup = nlohmann::json::array();
    for (const SetupStep& step : renderer.setup_steps())
        setup.push_back({{"step", step.step}, {"ms", step.ms}, {"cached", step.cached}});
    const HmdProfile& hmd = renderer.hmd();
    nlohmann::json report = {{"passes", passes},
            {"setup", setup},
            {"pass_gpu_ms", pass_ms},
            {"gpu_ms", stats.gpu_ms},
            {"cpu_record_ms", stats.cpu_record_ms},
            {"draws", stats.draws},
            {"culled", stats.culled},
            {"scene", scene.name},
            {"hmd", hmd.name},
            {"stereo", to_string(renderer.options().stereo)},
            {"stereo_reason", stereo.reason},
            {"distortion", distortion_label(renderer.options())},
            {"lens_mesh_cells", renderer.options().distortion && renderer.options().distortion_path == DistortionPath::Mesh
                                    ? nlohmann::json(renderer.lens_mesh_cells())
                                    : nlohmann::json(nullptr)},
            {"resolution_scale", renderer.options().resolution_scale},
            {"eye_resolution", {hmd.eye_resolution[0], hmd.eye_resolution[1]}},
            {"device", ctx.device_name()},
            {"antialiasing", antialiasing_report(renderer)},
            {"foveation", foveation_report(renderer)}};
    // A single image is a first frame: the adapted luminance equals the frame's.
    if (stats.exposure)
        report["exposure"] = {{"frame_luminance", stats.exposure->frame_luminance},
                              {"adapted_luminance", stats.exposure->adapted_luminance}};
    return report;
}

void run_render(const RenderFlags& flags) {
    if (!(flags.scale > 0.0f && flags.scale <= 1.0f)) throw InputError("--scale: expected a value in (0, 1]");
    const StereoChoice stereo_choice = parse_stereo_choice(flags.stereo);
    RendererOptions options;
    apply_distortion_option(flags.distortion, options);
    apply_msaa_option(flags.msaa, options);
    apply_foveation_option(flags.foveation, options);
    HmdProfile hmd = resolve_hmd(flags.hmd.empty() ? default_hmd_name() : flags.hmd);
    Scene scene = load_scene_or_default(flags.scene);
    light_if_unlit(scene, flags.scene);
    const Pose head = initial_pose(scene, hmd, flags.scene, flags.pose);
    ensure_output_dir(flags.out);

    vk::VulkanContext ctx(context_options(flags.device));
    const StereoDecision stereo = decide_stereo_mode(ctx, stereo_choice);
    options.stereo = stereo.mode;
    options.distortion = !flags.no_distortion;
    options.hdr_output = flags.hdr;
    options.resolution_scale = flags.scale;
    StereoRenderer renderer(ctx, hmd, scene, options);
    const FrameStats stats = renderer.render(head);
    StereoImages images = renderer.read_back();
    require_silent_validation(ctx);

    const std::filesystem::path dir = flags.out;
    const char* names[2] = {"left", "right"};
    OutputFiles files;
    for (int eye = 0; eye < 2; ++eye) {
        files.add(dir / (std::string(names[eye]) + ".png"), [&, eye](const std::filesystem::path& p) {
            write_png_rgba8(p, images.panel_width, images.panel_height, images.panel[eye].data());
        });
        if (flags.hdr)
            files.add(dir / (std::string(names[eye]) + ".exr"), [&, eye](const std::filesystem::path& p) {
                write_exr_rgb(p, images.hdr_width, images.hdr_height, images.hdr[eye].data());
            });
    }
    const nlohmann::json report = frame_report(stats, renderer, scene, ctx, stereo);
    if (!flags.report.empty())
        files.add(flags.report, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    files.commit();

    std::printf("rendered %s on %s (%ux%u per eye, %s) in %.1f ms GPU\n", scene.name.c_str(), hmd.name.c_str(),
                images.panel_width, images.panel_height, to_string(stereo.mode), stats.gpu_ms);
    std::printf("  %s\n  %s\n", (dir / "left.png").c_str(), (dir / "right.png").c_str());
    if (flags.hdr) std::printf("  %s\n  %s\n", (dir / "left.exr").c_str(), (dir / "right.exr").c_str());
    if (!flags.report.empty()) std::printf("  %s\n", flags.report.c_str());
}

}  // namespace

void register_render_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<RenderFlags>();
    CLI::App* cmd = app.add_subcommand("render", "Render both eyes for one head pose to PNG (and EXR)");
    cmd->add_option("--scene", flags->scene, "Scene: .gltf, .glb or scene .json (default: the embedded scene)");
    cmd->add_option("--hmd", flags->hmd, "Headset: built-in name or profile .json (default: parallax hmd list)");
    cmd->add_option("--pose", flags->pose, "Head pose X,Y,Z,QX,QY,QZ,QW (default: framed for the scene)");
    cmd->add_option("--out", flags->out, "Output folder")->capture_default_str();
    cmd->add_option("--report", flags->report, "Write a JSON report of the passes and their GPU times");
    cmd->add_flag("--hdr", flags->hdr, "Also write left.exr/right.exr: linear radiance before tone mapping and distortion");
    cmd->add_flag("--no-distortion", flags->no_distortion, "Write undistorted panel images");
    add_distortion_option(*cmd, flags->distortion);
    add_msaa_option(*cmd, flags->msaa);
    add_foveation_option(*cmd, flags->foveation);
    cmd->add_option("--scale", flags->scale, "Render-resolution scale of the eye resolution, (0, 1]")->capture_default_str();
    cmd->add_option("--stereo", flags->stereo, "auto (multiview where the device renders it correctly), multiview or two-pass")->capture_default_str();
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] {
        run_render(*flags);
        result.exit_code = 0;
    });
}

}  // namespace parallax
