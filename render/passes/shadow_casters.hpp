#pragma once
// The depth-only draw of the scene's shadow casters, shared by the shadow passes (the
// cascades of the directional light, the spot light's map): one pipeline on
// shadow.vert/shadow.frag that picks its light matrix from the frame uniforms by index.
// Not a pass itself: each pass owns one and records it into its own attachment.
#include <vector>

#include "render/frame_resources.hpp"
#include "render/frame_uniform_set.hpp"
#include "render/scene_gpu.hpp"

namespace parallax {

// The cascades' depth is linear (orthographic projections over 2r + the caster distance), so
// 16 bits give 1/65536 of that range everywhere; the spot light's is perspective and keeps 32.
constexpr VkFormat kCascadeShadowFormat = VK_FORMAT_D16_UNORM;
// shaders/frame.glsl's kCascadeDepthQuantum (1/65535, added to every cascade comparison's
// bias) is one step of this format: another format needs another step there.
static_assert(kCascadeShadowFormat == VK_FORMAT_D16_UNORM, "update kCascadeDepthQuantum in shaders/frame.glsl");
constexpr VkFormat kSpotShadowFormat = VK_FORMAT_D32_SFLOAT;
// Light-matrix index of the spot light's map; 0 … 2·kMaxShadowCascades − 1 are cascade layers.
constexpr uint32_t kSpotShadowMatrix = 2 * kMaxShadowCascades;

class ShadowCasters {
public:
    ShadowCasters(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame);

    // Builds the pipeline once: shadow maps have view mask 0 whatever the stereo mode.
    void prepare(VkFormat depth_format);
    // Every caster's depth through light matrix `matrix` into the open rendering scope.
    void record(VkCommandBuffer cmd, uint32_t matrix) const;

private:
    vk::VulkanContext& ctx_;
    const Scene& scene_;
    const SceneGpu& gpu_;
    std::vector<int> casters_;  // opaque and masked instances (all of them: casters outside
                                // the eyes' view still shadow what is inside it)
    FrameUniformSet frame_set_;
    vk::Handle<VkPipelineLayout> layout_;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
