#include "render/ibl/compute_kernel.hpp"

#include <vector>

#include "render/vk/check.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax::ibl {
namespace {

// Binding i of the kernel's one set has type types[i].
std::vector<vk::DescriptorBinding> numbered(std::span<const VkDescriptorType> types) {
    std::vector<vk::DescriptorBinding> bindings;
    for (uint32_t i = 0; i < types.size(); ++i) bindings.push_back({i, types[i], 1});
    return bindings;
}

}  // namespace

ComputeKernel::ComputeKernel(VkDevice device, std::span<const uint32_t> spirv,
                             std::span<const VkDescriptorType> bindings, uint32_t push_bytes, uint32_t max_sets)
    : device_(device), push_bytes_(push_bytes) {
    const std::vector<vk::DescriptorBinding> numbered_bindings = numbered(bindings);
    set_layout_ = vk::make_set_layout(device, numbered_bindings, VK_SHADER_STAGE_COMPUTE_BIT);
    pool_ = vk::make_descriptor_pool(device, numbered_bindings, max_sets);
    const VkDescriptorSetLayout set_layout = set_layout_;
    layout_ = vk::make_pipeline_layout(device, std::span(&set_layout, 1), push_bytes, VK_SHADER_STAGE_COMPUTE_BIT);

    vk::Handle<VkShaderModule> module = vk::make_shader(device, spirv);
    VkComputePipelineCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO;
    info.stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
    info.stage.stage = VK_SHADER_STAGE_COMPUTE_BIT;
    info.stage.module = module;
    info.stage.pName = "main";
    info.layout = layout_;
    VkPipeline pipeline;
    PX_VK(vkCreateComputePipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    pipeline_ = vk::Handle<VkPipeline>(pipeline, [device](VkPipeline p) { vkDestroyPipeline(device, p, nullptr); });
}

VkDescriptorSet ComputeKernel::new_set() { return vk::allocate_set(device_, pool_, set_layout_); }

void ComputeKernel::write_buffer(VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize size) const {
    vk::write_buffer_descriptor(device_, set, binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, buffer, size);
}

void ComputeKernel::write_storage(VkDescriptorSet set, uint32_t binding, VkImageView view) const {
    vk::write_image_descriptor(device_, set, binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, view, VK_NULL_HANDLE,
                               VK_IMAGE_LAYOUT_GENERAL);
}

void ComputeKernel::write_sampled(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler,
                                  VkImageLayout layout) const {
    vk::write_image_descriptor(device_, set, binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, view, sampler,
                               layout);
}

void ComputeKernel::dispatch(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, uint32_t width,
                             uint32_t height, uint32_t depth) const {
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, pipeline_);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, layout_, 0, 1, &set, 0, nullptr);
    if (push_bytes_ > 0) vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_COMPUTE_BIT, 0, push_bytes_, push);
    vkCmdDispatch(cmd, (width + 7) / 8, (height + 7) / 8, depth);
}

void compute_barrier(VkCommandBuffer cmd) {
    VkMemoryBarrier2 barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
    barrier.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    barrier.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    barrier.dstStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    barrier.dstAccessMask = VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_SAMPLED_READ_BIT;
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace parallax::ibl
