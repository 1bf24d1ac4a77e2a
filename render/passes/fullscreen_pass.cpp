#include "render/passes/fullscreen_pass.hpp"

#include <cstring>
#include <utility>

#include "shaders/fullscreen.vert.spv.h"

namespace parallax {

FullscreenPass::FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                               std::span<const uint32_t> fragment_spirv, std::span<const uint32_t> vertex_spirv)
    : FullscreenPass(ctx, frame, fragment_spirv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}}, sizeof(uint32_t), {}, vertex_spirv}) {}

FullscreenPass::FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame,
                               std::span<const uint32_t> fragment_spirv, FullscreenConfig config)
    : ctx_(ctx), frame_(frame), fragment_spirv_(fragment_spirv), config_(std::move(config)) {
    if (config_.vertex_spirv.empty()) config_.vertex_spirv = fullscreen_vert_spv;
    VkDevice device = ctx.device();
    std::vector<vk::DescriptorBinding> bindings{{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}};
    for (uint32_t i = 0; i < config_.inputs.size(); ++i)
        bindings.push_back({1 + i, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1});
    if (config_.uniform) bindings.push_back({config_.uniform->binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1});
    set_layout_ = vk::make_set_layout(device, bindings);
    pool_ = vk::make_descriptor_pool(device, bindings, 1);
    set_ = vk::allocate_set(device, pool_, set_layout_);
    vk::write_buffer_descriptor(device, set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.uniforms(),
                                sizeof(FrameUniforms));
    if (config_.uniform)
        vk::write_buffer_descriptor(device, set_, config_.uniform->binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                    config_.uniform->buffer, config_.uniform->bytes);
    const VkDescriptorSetLayout sets[] = {set_layout_};
    layout_ = vk::make_pipeline_layout(device, sets, config_.push_bytes);
}

void FullscreenPass::prepare(const PassSetup& setup) {
    for (uint32_t i = 0; i < config_.inputs.size(); ++i) {
        const FullscreenInput& in = config_.inputs[i];
        const auto it = setup.sampled.find(in.image);
        const VkImageView view = it != setup.sampled.end() ? it->second : in.standin;
        vk::write_image_descriptor(ctx_.device(), set_, 1 + i, 0, view,
                                   in.nearest ? frame_.nearest_clamp_sampler() : frame_.linear_clamp_sampler());
    }
    if (setup.view_mask == view_mask_ && setup.color_formats == color_formats_) return;
    view_mask_ = setup.view_mask;
    color_formats_ = setup.color_formats;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = config_.vertex_spirv;
    desc.fragment_spirv = fragment_spirv_;
    desc.layout = layout_;
    desc.color_formats = setup.color_formats;
    desc.view_mask = setup.view_mask;
    desc.specialization = config_.specialization;
    FullscreenQuad::describe(desc);
    describe(desc);
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
    variant_pipelines_.clear();
    for (const std::vector<uint32_t>& specialization : variants_) {
        desc.specialization = specialization;
        variant_pipelines_.push_back(vk::make_graphics_pipeline(ctx_.device(), desc));
    }
}

size_t FullscreenPass::add_variant(std::vector<uint32_t> specialization) {
    variants_.push_back(std::move(specialization));
    return variants_.size();
}

void FullscreenPass::bind_variant(VkCommandBuffer cmd, size_t variant) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, variant == 0 ? pipeline_.get() : variant_pipelines_.at(variant - 1).get());
}

std::vector<uint8_t> FullscreenPass::push_constants(const PassContext& ctx) const {
    std::vector<uint8_t> bytes(sizeof(uint32_t));
    std::memcpy(bytes.data(), &ctx.eye_base, sizeof(uint32_t));
    return bytes;
}

void FullscreenPass::record(const PassContext& ctx) {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    const std::vector<uint8_t> push = push_constants(ctx);
    vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       uint32_t(push.size()), push.data());
    draw(ctx);
}

void FullscreenPass::draw(const PassContext& ctx) { frame_.fullscreen_quad().draw(ctx.cmd); }

}  // namespace parallax
