#pragma once
// The shared mechanism of image-to-image passes: one fullscreen triangle per view, the
// frame uniforms at set 0 binding 0, one sampled input array at binding 1, the eye in a
// push constant. A subclass names itself, declares its IO and brings its shader; one that
// draws geometry of its own (the lens mesh) adds its vertex input and replaces the draw.
#include <span>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"

namespace parallax {

class FullscreenPass : public RenderPass {
public:
    FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                   std::span<const uint32_t> fragment_spirv, std::span<const uint32_t> vertex_spirv = {});

    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

protected:
    const std::string& input() const { return input_; }
    // Called before the pipeline is built: vertex input, specialisation constants.
    virtual void describe(vk::GraphicsPipelineDesc& desc) const { (void)desc; }
    // After the pipeline, set and eye are bound: one triangle covering the viewport.
    virtual void draw(const PassContext& ctx);
    bool multiview() const { return view_mask_ != 0; }

private:
    vk::VulkanContext& ctx_;
    const FrameResources& frame_;
    std::string input_;
    std::span<const uint32_t> fragment_spirv_;
    std::span<const uint32_t> vertex_spirv_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
