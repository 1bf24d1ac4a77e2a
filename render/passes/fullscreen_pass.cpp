#include "render/passes/fullscreen_pass.hpp"

#include "shaders/fullscreen.vert.spv.h"

namespace parallax {

FullscreenPass::FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                               std::span<const uint32_t> fragment_spirv, std::span<const uint32_t> vertex_spirv)
    : ctx_(ctx),
      frame_(frame),
      input_(std::move(input)),
      fragment_spirv_(fragment_spirv),
      vertex_spirv_(vertex_spirv.empty() ? std::span<const uint32_t>(fullscreen_vert_spv) : vertex_spirv) {
    VkDevice device = ctx.device();
    const vk::DescriptorBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
    };
    set_layout_ = vk::make_set_layout(device, bindings);
    pool_ = vk::make_descriptor_pool(device, bindings, 1);
    set_ = vk::allocate_set(device, pool_, set_layout_);
    vk::write_buffer_descriptor(device, set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.uniforms(),
                                sizeof(FrameUniforms));
    const VkDescriptorSetLayout sets[] = {set_layout_};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(uint32_t));
}

void FullscreenPass::prepare(const PassSetup& setup) {
    vk::write_image_descriptor(ctx_.device(), set_, 1, 0, setup.sampled.at(input_), frame_.linear_clamp_sampler());
    if (setup.view_mask == view_mask_) return;
    view_mask_ = setup.view_mask;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = vertex_spirv_;
    desc.fragment_spirv = fragment_spirv_;
    desc.layout = layout_;
    desc.color_formats = setup.color_formats;
    desc.view_mask = setup.view_mask;
    describe(desc);
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void FullscreenPass::record(const PassContext& ctx) {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(uint32_t), &ctx.eye_base);
    draw(ctx);
}

void FullscreenPass::draw(const PassContext& ctx) { vkCmdDraw(ctx.cmd, 3, 1, 0, 0); }

}  // namespace parallax
