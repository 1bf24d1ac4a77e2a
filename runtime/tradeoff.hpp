#pragma once
// `parallax tradeoff`: what a quality knob buys (docs/performance.md, "Speed and
// accuracy"). The scene is rendered at each setting of a knob's ladder and at a reference
// setting, from one fixed head pose; each setting's cost (median over frames) and its HDR
// error against the reference (runtime/image_error.hpp) make one point of the curve.
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/hmd/hmd_profile.hpp"
#include "render/ibl/environment_lighting.hpp"
#include "render/scene/antialiasing.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_renderer.hpp"
#include "runtime/image_error.hpp"
#include "runtime/inter_eye_difference.hpp"
#include "tracking/pose.hpp"

namespace parallax {

namespace vk {
class VulkanContext;
}

enum class TradeoffKnob { Shadows, Ibl, ShadingRate, Bloom, Dof, MotionBlur, Resolution, Antialiasing, Foveation, Shafts, Ao };
// "shadows", "ibl", "shading_rate", "bloom", "dof", "motion_blur", "resolution",
// "antialiasing", "foveation", "shafts", "ao"; else InputError
TradeoffKnob parse_tradeoff_knob(const std::string& text);
const char* to_string(TradeoffKnob knob);

struct TradeoffSetting {
    std::string label;
    LightShadow shadow;   // Shadows: replaces the first shadow-casting directional light's
    IblSettings ibl;      // Ibl: the precompute's settings (never the disk cache)
    bool shadow_per_eye = false;
    // ShadingRate: instances farther than this are shaded per vertex (infinity: none).
    float per_vertex_beyond = std::numeric_limits<float>::infinity();
    // Bloom: replaces the scene's bloom (taps and tap scheme; the rest is the scene's).
    std::optional<BloomEffect> bloom;
    // Dof, MotionBlur: replace the scene's (samples; the rest is the scene's).
    std::optional<DofEffect> dof;
    std::optional<MotionBlurEffect> motion_blur;
    // Shafts: replaces the scene's effects.shafts (samples, block, pattern, scale).
    std::optional<ShaftsEffect> shafts;
    // Ao: replaces the scene's effects.ao (samples, block, pattern, scale, method; R, α and
    // the indirect light stay the scene's).
    std::optional<AoEffect> ao;
    // Resolution: the render scale as a fraction of the run's --scale (the governor's
    // steps); the panel stays native, so images of every setting compare pixel for pixel.
    double relative_scale = 1.0;
    // Antialiasing: replaces the scene's block (MSAA count, specular AA, post filter).
    std::optional<Antialiasing> antialiasing;
    // Antialiasing's reference: the headset's eye resolution × this per axis at the run's
    // scale (runtime/antialiasing_error.hpp: kSupersample), its panel undistorted at the
    // render size as nothing compares it — render images are never larger than the eye
    // resolution, so supersampling enlarges the eye, not the scale.
    uint32_t supersample = 1;
    // Foveation (docs/rendering.md, "Foveated rendering"): the inset and periphery; nullopt:
    // a uniform-scale point (relative_scale) of the curve the foveated points are judged against.
    std::optional<Foveation> foveation;
};

// MotionBlur: each measured frame follows one a refresh earlier with the head turned back
// by this rate (yaw), so the blur has motion to follow; the ladder blurs head motion.
constexpr double kTradeoffTurnDegPerS = 200.0;
// Antialiasing: every frame (the warm-up's included) turns the head on by this rate (yaw)
// for one refresh — a slow turn, the shared OptiTrack gameplay trace's median angular speed
// rounded (11°/s) — so the shimmer measure sees edges crawl by a fraction of a pixel.
constexpr double kTradeoffShimmerTurnDegPerS = 10.0;

// InputError (one line) when the scene has nothing the knob changes: no shadow-casting
// directional light, no environment, no geometry, or no effects.bloom / dof / motion_blur.
void require_knob_target(TradeoffKnob knob, const Scene& scene);
// Cheapest to dearest; fields the knob does not vary come from the scene. `msaa_counts`:
// the counts the antialiasing ladder compares (the device's, supported_sample_counts();
// by default only 1, which every device has).
std::vector<TradeoffSetting> tradeoff_ladder(TradeoffKnob knob, const Scene& scene,
                                             const std::vector<uint32_t>& msaa_counts = {1});
TradeoffSetting tradeoff_reference(TradeoffKnob knob, const Scene& scene);
// Shadows only: the setting at which shared and per-eye cascade sets are compared.
TradeoffSetting sharing_comparison_setting(const Scene& scene);

struct TradeoffRun {
    TradeoffKnob knob = TradeoffKnob::Shadows;
    Pose pose;
    StereoMode stereo = StereoMode::TwoPass;
    float scale = 0.5f;
    int frames = 5;  // measured, after one warm-up frame
};

struct SettingMeasurement {
    TradeoffSetting setting;
    double frame_ms = 0.0;       // median wall time of a stereo frame
    double cost_ms = 0.0;        // the knob's cost: shadow + forward GPU ms, the IBL precompute, or the whole frame's GPU ms
    double precompute_ms = 0.0;  // the IBL set-up step (0 without an environment)
    bool precompute_cached = false;  // never, as the ladder turns the disk cache off
    std::map<std::string, double> pass_gpu_ms;  // medians
    ImageError error;            // against the reference
    // The same, each render pixel weighed by the panel pixels the lens gives it
    // (render/lens_density.hpp): the error as the panel shows it.
    ImageError density_weighted_error;
    // On both eyes' native panels (runtime/panel_error.hpp), whatever the knob: the space the
    // governor's curves are measured in. Not for antialiasing (its frames turn).
    ImageError panel_error;
    double gpu_ms = 0.0;  // median of the whole frame's GPU ms
    // Antialiasing only: the error at silhouette pixels (runtime/antialiasing_error.hpp),
    // and the shimmer of the slow turn (pairs of consecutive measured frames).
    std::optional<ImageError> silhouette_error;  // none when the frame has no silhouette
    size_t silhouette_pixels = 0;
    std::optional<double> shimmer_rms;
    size_t shimmer_still_pixels = 0, shimmer_pixels = 0;
    // Shafts: the luminance error split by scale (tradeoff.cpp error_split): what a 5×5
    // box filter keeps (structure: banding, blotches) and what it removes (pixel noise).
    double structured_rmse = 0.0, noise_rmse = 0.0;
    // Shafts, Ao (on the HDR images): how far the two eyes disagree where they see the same surface
    // (runtime/inter_eye_difference.hpp); read against the reference's.
    std::optional<InterEyeDifference> inter_eye;
    // Ao: the error is the obscurance's (1 − A in [0, 1], both eyes' render pixels; PSNR at
    // peak 1, visible: |Δ| > kAoVisibleError); structured/noise split it like the shafts'.
    // Every knob: the median GPU ms of every pass but the panel's (the frame's
    // render-resolution work a knob's passes are a share of: the AO and shafts budgets).
    double render_work_ms = 0.0;
    double hdr_rmse = 0.0;  // Ao: the HDR image's RMSE against the reference's, kept for comparison
};

// Ao: an obscurance difference counts as visible above this (2 % of the ambient light:
// Weber's fraction for luminance).
constexpr double kAoVisibleError = 0.02;

// The label of a shafts setting's series in the plot: interleaved by M and size (a curve
// over N), the other patterns by pattern and size (a curve over M).
std::string shafts_series(const ShaftsEffect& shafts);
// The same for an AO setting (the ray-march reference variant its own series; at ½ and ¼
// size, measured at one N, by pattern and size: a curve over M).
std::string ao_series(const AoEffect& ao);

// Measures settings of one scene on one device. Every setting gets its own renderer, all
// alive at once, and the frames go round-robin (one frame of each setting per round), so a
// change of machine load during the run touches every setting alike — this machine is
// shared. settings[0] is the reference; every error is against its last frame's HDR images.
std::vector<SettingMeasurement> measure_settings(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                                                 const TradeoffRun& run, const std::vector<TradeoffSetting>& settings);

nlohmann::json to_json(const SettingMeasurement& m, TradeoffKnob knob);

}  // namespace parallax
