#pragma once
// The perspective shadow map of the first shadow-casting spot light: depth only, one 2D
// D32 image at the light's resolution, the same for both eyes (docs/rendering.md,
// "Shadows"). Not a per-eye pass: the graph records it once.
#include <optional>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"
#include "render/passes/shadow_casters.hpp"
#include "render/scene_gpu.hpp"
#include "render/spot_shadow.hpp"

namespace parallax {

constexpr const char* kSpotShadowMapImage = "spot_shadow_map";

// Index into Scene::lights of the first spot light with shadows enabled (point lights are
// not shadowed yet).
std::optional<size_t> shadowed_spot_light(const Scene& scene);

SpotShadowSettings spot_shadow_settings(const Light& light);

// What forward reads: the map's matrix and planes, the light index, strength and filter knobs.
GpuSpotShadow gpu_spot_shadow(const SpotShadow& shadow, const SpotShadowSettings& settings, size_t light,
                              float strength);

class SpotShadowPass final : public RenderPass {
public:
    SpotShadowPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                   const SpotShadowSettings& settings);

    std::string name() const override { return "spot_shadow"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

private:
    ShadowCasters casters_;
    SpotShadowSettings settings_;
};

}  // namespace parallax
