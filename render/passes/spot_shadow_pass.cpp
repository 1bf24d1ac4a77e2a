#include "render/passes/spot_shadow_pass.hpp"

#include <algorithm>

namespace parallax {

std::optional<size_t> shadowed_spot_light(const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size() && i < kMaxLights; ++i)
        if (scene.lights[i].type == Light::Type::Spot && scene.lights[i].shadow.enabled) return i;
    return std::nullopt;
}

SpotShadowSettings spot_shadow_settings(const Light& light) {
    SpotShadowSettings s;
    s.resolution = uint32_t(std::max(1, light.shadow.resolution));
    s.depth_bias = light.shadow.depth_bias;
    s.normal_offset = light.shadow.normal_offset;
    s.pcf_radius = light.shadow.pcf_radius;
    return s;
}

GpuSpotShadow gpu_spot_shadow(const SpotShadow& shadow, const SpotShadowSettings& settings, size_t light,
                              float strength) {
    GpuSpotShadow g{};
    g.view_projection = shadow.view_projection;
    g.position_near = glm::vec4(shadow.position, shadow.near);
    g.direction_far = glm::vec4(shadow.direction, shadow.far);
    g.params = glm::vec4(1.0f, float(light), std::clamp(strength, 0.0f, 1.0f), shadow.texel_per_metre);
    g.filtering = glm::vec4(settings.depth_bias, settings.normal_offset, float(settings.pcf_radius),
                            float(settings.resolution));
    return g;
}

SpotShadowPass::SpotShadowPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu,
                               const FrameResources& frame, const SpotShadowSettings& settings)
    : casters_(ctx, scene, gpu, frame), settings_(settings) {}

PassIO SpotShadowPass::declare() const {
    PassIO io;
    // One layer: the graph gives it a 2D view, which forward samples as a sampler2D.
    GraphImageDesc desc{kSpotShadowFormat, SizeClass::Render, 1, VkExtent2D{settings_.resolution, settings_.resolution}};
    io.depth = DepthWrite{kSpotShadowMapImage, desc, 1.0f};  // standard depth: far = 1
    io.per_view = false;
    return io;
}

void SpotShadowPass::prepare(const PassSetup& setup) { casters_.prepare(setup.depth_format); }

void SpotShadowPass::record(const PassContext& ctx) { casters_.record(ctx.cmd, kSpotShadowMatrix); }

}  // namespace parallax
