#pragma once
// One compute shader with its descriptor layout (compute stage only), push constants and a
// pool for a fixed number of sets: the precomputation kernels are each dispatched a few
// times (once per mip) with different images, so each dispatch gets a fresh set.
#include <cstdint>
#include <span>
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::ibl {

class ComputeKernel {
public:
    ComputeKernel(VkDevice device, std::span<const uint32_t> spirv, std::span<const VkDescriptorType> bindings,
                  uint32_t push_bytes, uint32_t max_sets);

    VkDescriptorSet new_set();
    void write_buffer(VkDescriptorSet set, uint32_t binding, VkBuffer buffer, VkDeviceSize size) const;
    // Storage images and sampled images are both used in GENERAL layout during the build,
    // except the equirect input, which stays SHADER_READ_ONLY_OPTIMAL.
    void write_storage(VkDescriptorSet set, uint32_t binding, VkImageView view) const;
    void write_sampled(VkDescriptorSet set, uint32_t binding, VkImageView view, VkSampler sampler,
                       VkImageLayout layout) const;
    // Binds and dispatches enough 8×8 groups to cover width × height × depth.
    void dispatch(VkCommandBuffer cmd, VkDescriptorSet set, const void* push, uint32_t width, uint32_t height,
                  uint32_t depth) const;

private:
    VkDevice device_;
    uint32_t push_bytes_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    vk::Handle<VkPipelineLayout> layout_;
    vk::Handle<VkPipeline> pipeline_;
};

// Makes compute-shader writes visible to the next dispatch's reads and samples.
void compute_barrier(VkCommandBuffer cmd);

}  // namespace parallax::ibl
