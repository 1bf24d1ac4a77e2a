#include "render/passes/shadow_pass.hpp"

#include <algorithm>

namespace parallax {

std::optional<size_t> shadowed_light(const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size() && i < kMaxLights; ++i)
        if (scene.lights[i].type == Light::Type::Directional && scene.lights[i].shadow.enabled) return i;
    return std::nullopt;
}

CascadeSettings cascade_settings(const Light& light) {
    CascadeSettings s;
    s.cascades = std::clamp(light.shadow.cascades, 1, kMaxCascades);
    s.resolution = uint32_t(std::max(1, light.shadow.resolution));
    s.lambda = light.shadow.split_lambda;
    s.blend_band = light.shadow.blend_band;
    s.distance = light.shadow.distance;
    s.depth_bias = light.shadow.depth_bias;
    s.normal_offset = light.shadow.normal_offset;
    s.pcf_radius = light.shadow.pcf_radius;
    return s;
}

GpuShadows gpu_shadows(const std::vector<std::vector<Cascade>>& sets, const CascadeSettings& settings, size_t light,
                       float strength) {
    GpuShadows g{};
    if (sets.empty()) return g;
    const size_t set_count = std::min<size_t>(sets.size(), 2);
    const size_t count = std::min<size_t>(sets[0].size(), kMaxShadowCascades);
    for (size_t s = 0; s < 2; ++s) {
        // A shared set fills both slots, so per-set lookups never read zeros.
        const std::vector<Cascade>& cascades = sets[std::min(s, set_count - 1)];
        for (size_t i = 0; i < count && i < cascades.size(); ++i) {
            const Cascade& c = cascades[i];
            if (s < set_count) g.cascades[s * count + i] = c.view_projection;
            g.split_far[i] = c.split_far;
            g.texel[s][i] = c.texel;
            // Orthographic: clip z = (distance along the light) / (back + radius) (fit_cascade).
            g.depth_per_metre[s][i] = 1.0f / (2.0f * c.radius + std::max(0.0f, settings.caster_distance));
        }
    }
    g.sets = glm::vec4(float(set_count), 0.0f, 0.0f, 0.0f);
    g.params = glm::vec4(float(count), float(light), std::clamp(strength, 0.0f, 1.0f), settings.blend_band);
    g.filtering = glm::vec4(settings.depth_bias, settings.normal_offset, float(settings.pcf_radius), float(settings.resolution));
    return g;
}

ShadowPass::ShadowPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                       const CascadeSettings& settings, int cascade_sets)
    : casters_(ctx, scene, gpu, frame), settings_(settings), sets_(std::clamp(cascade_sets, 1, 2)) {}

PassIO ShadowPass::declare() const {
    PassIO io;
    // At least two layers: a one-layer image would get a 2D view, and forward samples a 2D
    // array. The extra layer is only cleared (record() draws nothing into it).
    GraphImageDesc desc{kCascadeShadowFormat, SizeClass::Render, uint32_t(std::max(settings_.cascades * sets_, 2)),
                        VkExtent2D{settings_.resolution, settings_.resolution}};
    io.depth = DepthWrite{kShadowMapImage, desc, 1.0f};  // standard depth: far = 1
    io.per_view = false;
    return io;
}

void ShadowPass::prepare(const PassSetup& setup) { casters_.prepare(setup.depth_format); }

void ShadowPass::record(const PassContext& ctx) {
    // The layer being rendered (PassIO::per_view = false) is its matrix; an unused second
    // layer of a one-cascade map is only cleared.
    if (int(ctx.eye_base) < settings_.cascades * sets_) casters_.record(ctx.cmd, ctx.eye_base);
}

}  // namespace parallax
