#include "render/passes/distortion_pass.hpp"

#include "shaders/distortion.frag.spv.h"
#include "shaders/fullscreen.vert.spv.h"

namespace parallax {

DistortionPass::DistortionPass(vk::VulkanContext& ctx, const FrameResources& frame, bool distort)
    : ctx_(ctx), frame_(frame), distort_(distort) {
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

PassIO DistortionPass::declare() const {
    PassIO io;
    io.sampled = {"hdr_color"};
    io.color.push_back({"panel", {kPanelFormat, SizeClass::Panel, 2}, std::array<float, 4>{0, 0, 0, 1}});
    io.extent = SizeClass::Panel;
    io.late = true;
    return io;
}

void DistortionPass::prepare(const PassSetup& setup) {
    vk::write_image_descriptor(ctx_.device(), set_, 1, 0, setup.sampled.at("hdr_color"), frame_.linear_clamp_sampler());
    if (setup.view_mask == view_mask_) return;
    view_mask_ = setup.view_mask;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = fullscreen_vert_spv;
    desc.fragment_spirv = distortion_frag_spv;
    desc.layout = layout_;
    desc.color_formats = setup.color_formats;
    desc.view_mask = setup.view_mask;
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void DistortionPass::record(const PassContext& ctx) {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(uint32_t), &ctx.eye_base);
    vkCmdDraw(ctx.cmd, 3, 1, 0, 0);
}

}  // namespace parallax
