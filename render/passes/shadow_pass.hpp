#pragma once
// The cascaded shadow map of the first shadow-casting directional light: depth only, one
// D32 layer per cascade at the light's resolution, shared by both eyes (docs/rendering.md,
// "Shadows"). Not a per-eye pass: the graph records one scope per cascade layer.
#include <optional>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"
#include "render/passes/shadow_casters.hpp"
#include "render/scene_gpu.hpp"
#include "render/shadow_cascades.hpp"

namespace parallax {

constexpr const char* kShadowMapImage = "shadow_map";

// Index into Scene::lights of the light that casts the shadows: the first directional
// light with shadows enabled (point and spot lights are not shadowed yet).
std::optional<size_t> shadowed_light(const Scene& scene);

// The cascade settings for that light (cascades clamped to kMaxCascades).
CascadeSettings cascade_settings(const Light& light);

// What forward reads: the cascade sets (one shared, or one per eye), the light index and
// the filter knobs.
GpuShadows gpu_shadows(const std::vector<std::vector<Cascade>>& sets, const CascadeSettings& settings, size_t light,
                       float strength);

class ShadowPass final : public RenderPass {
public:
    // `sets`: 1, the cascade set shared by both eyes; 2, one per eye (the comparison only).
    ShadowPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
               const CascadeSettings& settings, int sets = 1);

    std::string name() const override { return "shadow"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

private:
    ShadowCasters casters_;
    CascadeSettings settings_;
    int sets_ = 1;
};

}  // namespace parallax
