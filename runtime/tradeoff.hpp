#pragma once
// `parallax tradeoff`: what a quality knob buys (docs/performance.md, "Speed and
// accuracy"). The scene is rendered at each setting of a knob's ladder and at a reference
// setting, from one fixed head pose; each setting's cost (median over frames) and its HDR
// error against the reference (runtime/image_error.hpp) make one point of the curve.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "render/hmd/hmd_profile.hpp"
#include "render/ibl/environment_lighting.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_renderer.hpp"
#include "runtime/image_error.hpp"
#include "tracking/pose.hpp"

namespace parallax {

namespace vk {
class VulkanContext;
}

enum class TradeoffKnob { Shadows, Ibl };
TradeoffKnob parse_tradeoff_knob(const std::string& text);  // "shadows", "ibl"; else InputError
const char* to_string(TradeoffKnob knob);

struct TradeoffSetting {
    std::string label;
    LightShadow shadow;   // Shadows: replaces the first shadow-casting directional light's
    IblSettings ibl;      // Ibl: the precompute's settings (never the disk cache)
    bool shadow_per_eye = false;
};

// InputError (one line) when the scene has nothing the knob changes: no shadow-casting
// directional light, or no environment.
void require_knob_target(TradeoffKnob knob, const Scene& scene);
// Cheapest to dearest; fields the knob does not vary come from the scene.
std::vector<TradeoffSetting> tradeoff_ladder(TradeoffKnob knob, const Scene& scene);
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
    double cost_ms = 0.0;        // the knob's cost: shadow + forward GPU ms, or the IBL precompute
    double precompute_ms = 0.0;  // the IBL set-up step (0 without an environment)
    std::map<std::string, double> pass_gpu_ms;  // medians
    ImageError error;            // against the reference
};

// Renders settings of one scene on one device and compares them with the reference,
// which the constructor renders first and keeps (both eyes' HDR images).
class TradeoffMeasurer {
public:
    TradeoffMeasurer(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, const TradeoffRun& run,
                     const TradeoffSetting& reference);
    const SettingMeasurement& reference() const { return reference_; }
    SettingMeasurement measure(const TradeoffSetting& setting);

private:
    SettingMeasurement render(const TradeoffSetting& setting, StereoImages& images);

    vk::VulkanContext& ctx_;
    const HmdProfile& hmd_;
    const Scene& scene_;
    TradeoffRun run_;
    StereoImages reference_images_;
    SettingMeasurement reference_;
};

nlohmann::json to_json(const SettingMeasurement& m, TradeoffKnob knob);

}  // namespace parallax
