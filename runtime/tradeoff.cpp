#include "runtime/tradeoff.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "render/passes/shadow_pass.hpp"
#include "runtime/input_error.hpp"

namespace parallax {
namespace {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The light the shadows knob changes: the renderer shadows only the first directional one.
std::optional<size_t> shadow_target(const Scene& scene) {
    const std::optional<size_t> light = shadowed_light(scene);
    if (light && scene.lights[*light].type == Light::Type::Directional) return light;
    return std::nullopt;
}

TradeoffSetting shadow_setting(const Scene& scene, int cascades, int resolution, int pcf_radius) {
    TradeoffSetting s;
    s.shadow = scene.lights[*shadow_target(scene)].shadow;
    s.shadow.cascades = cascades;
    s.shadow.resolution = resolution;
    s.shadow.pcf_radius = pcf_radius;
    s.label = std::to_string(cascades) + "x" + std::to_string(resolution) + " r" + std::to_string(pcf_radius);
    return s;
}

TradeoffSetting ibl_setting(uint32_t prefilter_samples) {
    TradeoffSetting s;
    s.ibl = default_ibl_settings();
    s.ibl.cache_dir.clear();  // the precompute is the cost being measured
    s.ibl.progress = false;   // the command prints its own progress
    s.ibl.prefilter_samples = prefilter_samples;
    s.label = std::to_string(prefilter_samples) + " spp";
    return s;
}

// The scene as the setting wants it (a copy only when something changes).
struct SceneForSetting {
    std::optional<Scene> copy;
    const Scene& scene;
};

SceneForSetting scene_for(const Scene& base, TradeoffKnob knob, const TradeoffSetting& setting) {
    if (knob != TradeoffKnob::Shadows) return {std::nullopt, base};
    SceneForSetting s{Scene(base), base};
    s.copy->lights[*shadow_target(base)].shadow = setting.shadow;
    return s;
}

struct FrameSamples {
    std::vector<double> frame_ms, cost_ms;
    std::map<std::string, std::vector<double>> pass_ms;
};

double pass_ms(const FrameStats& stats, const char* name) {
    for (const PassTime& p : stats.passes)
        if (p.pass == name) return p.gpu_ms;
    return 0.0;
}

void record(const FrameStats& stats, double ms, FrameSamples& samples) {
    samples.frame_ms.push_back(ms);
    samples.cost_ms.push_back(pass_ms(stats, "shadow") + pass_ms(stats, "forward"));
    for (const PassTime& p : stats.passes) samples.pass_ms[p.pass].push_back(p.gpu_ms);
}

}  // namespace

TradeoffKnob parse_tradeoff_knob(const std::string& text) {
    if (text == "shadows") return TradeoffKnob::Shadows;
    if (text == "ibl") return TradeoffKnob::Ibl;
    throw InputError("--knob: expected shadows or ibl, got '" + text + "'");
}

const char* to_string(TradeoffKnob knob) { return knob == TradeoffKnob::Shadows ? "shadows" : "ibl"; }

void require_knob_target(TradeoffKnob knob, const Scene& scene) {
    if (knob == TradeoffKnob::Shadows && !shadow_target(scene))
        throw InputError(scene.name + ": --knob shadows: the scene has no shadow-casting directional light");
    if (knob == TradeoffKnob::Ibl && scene.environment.kind == Environment::Kind::None)
        throw InputError(scene.name + ": --knob ibl: the scene has no environment");
}

std::vector<TradeoffSetting> tradeoff_ladder(TradeoffKnob knob, const Scene& scene) {
    std::vector<TradeoffSetting> ladder;
    if (knob == TradeoffKnob::Ibl) {
        for (uint32_t n : {8u, 16u, 32u, 64u, 128u, 256u, 512u, 1024u}) ladder.push_back(ibl_setting(n));
        return ladder;
    }
    // Resolution first (what sharpens the edge), then cascades (what spends it near the
    // eye), then the kernel (what smooths the steps): {cascades, resolution, PCF radius}.
    const int steps[][3] = {{1, 512, 0},  {1, 1024, 1}, {1, 2048, 1}, {2, 1024, 1}, {2, 2048, 1},
                            {4, 1024, 1}, {4, 2048, 1}, {4, 2048, 2}, {4, 4096, 1}, {4, 4096, 2}};
    for (const auto& s : steps) ladder.push_back(shadow_setting(scene, s[0], s[1], s[2]));
    return ladder;
}

TradeoffSetting tradeoff_reference(TradeoffKnob knob, const Scene& scene) {
    // Shadows: a point-like sun casts hard shadows, so the converged image is the
    // highest-resolution map with a kernel just wide enough to anti-alias its edge —
    // 4 cascades of 8192² (texels 4× smaller than the 2048² default's) and 5×5 PCF.
    // IBL: 4096 GGX samples per texel, 32× the default.
    TradeoffSetting s = knob == TradeoffKnob::Shadows ? shadow_setting(scene, 4, 8192, 2) : ibl_setting(4096);
    s.label = "reference " + s.label;
    return s;
}

TradeoffSetting sharing_comparison_setting(const Scene& scene) { return shadow_setting(scene, 4, 2048, 1); }

TradeoffMeasurer::TradeoffMeasurer(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                                   const TradeoffRun& run, const TradeoffSetting& reference)
    : ctx_(ctx), hmd_(hmd), scene_(scene), run_(run) {
    reference_ = render(reference, reference_images_);
    ImageErrorAccumulator self;
    for (int eye = 0; eye < 2; ++eye) self.add(reference_images_.hdr[eye], reference_images_.hdr[eye]);
    reference_.error = self.result();
}

SettingMeasurement TradeoffMeasurer::measure(const TradeoffSetting& setting) {
    StereoImages images;
    SettingMeasurement m = render(setting, images);
    ImageErrorAccumulator error;
    for (int eye = 0; eye < 2; ++eye) error.add(reference_images_.hdr[eye], images.hdr[eye]);
    m.error = error.result();
    std::fprintf(stderr, "  rmse %.5f, psnr %.2f dB, visible %.4f\n", m.error.rmse, m.error.psnr_db,
                 m.error.visible_fraction);
    return m;
}

SettingMeasurement TradeoffMeasurer::render(const TradeoffSetting& setting, StereoImages& images) {
    const SceneForSetting scene = scene_for(scene_, run_.knob, setting);
    RendererOptions options;
    options.stereo = run_.stereo;
    options.hdr_output = true;
    options.resolution_scale = run_.scale;
    options.shadow_per_eye = setting.shadow_per_eye;
    if (run_.knob == TradeoffKnob::Ibl) options.ibl = setting.ibl;
    StereoRenderer renderer(ctx_, hmd_, scene.copy ? *scene.copy : scene.scene, options);
    SettingMeasurement m;
    m.setting = setting;
    for (const SetupStep& step : renderer.setup_steps())
        if (step.step == "ibl") m.precompute_ms = step.ms;
    FrameSamples samples;
    for (int i = -1; i < run_.frames; ++i) {  // one warm-up frame, not counted
        const auto t0 = std::chrono::steady_clock::now();
        const FrameStats stats = renderer.render(run_.pose);
        const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
        if (i < 0) continue;
        record(stats, ms, samples);
        std::fprintf(stderr, "\r%s: frame %d/%d (%.1f ms)   ", setting.label.c_str(), i + 1, run_.frames, ms);
    }
    std::fprintf(stderr, "\n");
    images = renderer.read_back();
    m.frame_ms = median(samples.frame_ms);
    for (const auto& [name, ms] : samples.pass_ms) m.pass_gpu_ms[name] = median(ms);
    m.cost_ms = run_.knob == TradeoffKnob::Ibl ? m.precompute_ms : median(samples.cost_ms);
    return m;
}

nlohmann::json to_json(const SettingMeasurement& m, TradeoffKnob knob) {
    nlohmann::json j = {{"label", m.setting.label}, {"frame_ms", m.frame_ms}, {"cost_ms", m.cost_ms},
                        {"pass_gpu_ms", m.pass_gpu_ms}, {"rmse", m.error.rmse},
                        {"visible_fraction", m.error.visible_fraction}, {"pixels", m.error.pixels}};
    // JSON has no infinity: an image identical to the reference has "psnr_db": null.
    j["psnr_db"] = std::isfinite(m.error.psnr_db) ? nlohmann::json(m.error.psnr_db) : nlohmann::json(nullptr);
    if (knob == TradeoffKnob::Shadows) {
        const LightShadow& s = m.setting.shadow;
        j["shadow"] = {{"cascades", s.cascades}, {"resolution", s.resolution}, {"pcf_radius", s.pcf_radius},
                       {"per_eye", m.setting.shadow_per_eye}};
    } else {
        j["ibl"] = {{"prefilter_samples", m.setting.ibl.prefilter_samples},
                    {"irradiance_size", m.setting.ibl.irradiance_size},
                    {"prefilter_levels", m.setting.ibl.prefilter_levels}};
        j["precompute_ms"] = m.precompute_ms;
    }
    return j;
}

}  // namespace parallax
