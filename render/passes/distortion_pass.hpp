#pragma once
// The last pass: the panel image of each eye from its HDR render — rotational timewarp
// to the newest pose, lens distortion and chromatic-aberration pre-compensation (or a
// plain resample when distortion is off), then the display encoding (sRGB attachment).
#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"

namespace parallax {

constexpr VkFormat kPanelFormat = VK_FORMAT_R8G8B8A8_SRGB;

class DistortionPass final : public RenderPass {
public:
    DistortionPass(vk::VulkanContext& ctx, const FrameResources& frame, bool distort);

    std::string name() const override { return distort_ ? "distortion" : "panel_resample"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

private:
    vk::VulkanContext& ctx_;
    const FrameResources& frame_;
    bool distort_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
