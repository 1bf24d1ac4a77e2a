#pragma once
// Lens flare (section 4.2 of the digest; docs/rendering.md, "Lens flare"): sprite
// billboards on the line from the light's screen position through each eye's image centre,
// drawn with additive blending into the ¼-size glare image (onto the bloom when the scene
// has one, else onto black), which the composite adds before tone mapping. The light is
// the scene's brightest directional light (flare_light); its visibility is a depth test
// at its projected position (the depth image) in the vertex shader. See shaders/flare.*.
#include <optional>

#include <glm/glm.hpp>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

struct FlareLight {
    glm::vec3 toward{0.0f, 1.0f, 0.0f};  // world, unit, toward the light
    glm::vec3 radiance{0.0f};            // colour × intensity
};

// The brightest directional light (colour luminance × intensity); none without one.
std::optional<FlareLight> flare_light(const Scene& scene);

class FlarePass final : public RenderPass {
public:
    // `onto_bloom`: the glare image already holds the bloom (load it, do not clear).
    FlarePass(vk::VulkanContext& ctx, const FrameResources& frame, const FlareEffect& flare, const FlareLight& light,
              bool onto_bloom);

    std::string name() const override { return "flare"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

private:
    vk::VulkanContext& ctx_;
    FlareEffect flare_;
    FlareLight light_;
    bool onto_bloom_;
    vk::Image sprites_;
    vk::Handle<VkSampler> depth_sampler_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
