#pragma once
// Graphics pipelines for dynamic rendering, built from embedded SPIR-V. Viewport,
// scissor and cull mode are dynamic so one pipeline serves every resolution scale and
// both single- and double-sided materials.
#include <cstdint>
#include <span>
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::vk {

Handle<VkShaderModule> make_shader(VkDevice device, std::span<const uint32_t> spirv);

struct GraphicsPipelineDesc {
    std::span<const uint32_t> vertex_spirv;
    std::span<const uint32_t> fragment_spirv;  // empty: no fragment stage (depth only)
    VkPipelineLayout layout = VK_NULL_HANDLE;
    std::vector<VkVertexInputBindingDescription> vertex_bindings;
    std::vector<VkVertexInputAttributeDescription> vertex_attributes;
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    bool depth_test = false;
    bool depth_write = false;
    VkCompareOp depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // reverse-Z
    bool alpha_blend = false;
    bool additive_blend = false;  // destination + source (light added onto light: the lens flare)
    // destination × source alpha + source, the destination's alpha kept: a medium in front of
    // what was drawn (its extinction, then the light it scatters in: the light shafts' merge).
    bool extinction_blend = false;
    uint32_t view_mask = 0;  // 0b11 for multiview stereo
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the attachments' (PassSetup::samples)
    bool alpha_to_coverage = false;  // output alpha → sample coverage (only with samples > 1)
    std::vector<uint32_t> specialization;  // constant_id i = specialization[i], both stages
};

Handle<VkPipeline> make_graphics_pipeline(VkDevice device, const GraphicsPipelineDesc& desc);

// Graphics passes use both stages; the IBL compute kernels pass VK_SHADER_STAGE_COMPUTE_BIT.
constexpr VkShaderStageFlags kGraphicsStages = VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT;

Handle<VkPipelineLayout> make_pipeline_layout(VkDevice device, std::span<const VkDescriptorSetLayout> sets,
                                              uint32_t push_constant_bytes, VkShaderStageFlags stages = kGraphicsStages);

struct DescriptorBinding {
    uint32_t binding;
    VkDescriptorType type;
    uint32_t count = 1;
};
Handle<VkDescriptorSetLayout> make_set_layout(VkDevice device, std::span<const DescriptorBinding> bindings,
                                              VkShaderStageFlags stages = kGraphicsStages);
// A pool sized for `sets` copies of `bindings`.
Handle<VkDescriptorPool> make_descriptor_pool(VkDevice device, std::span<const DescriptorBinding> bindings,
                                              uint32_t sets);
VkDescriptorSet allocate_set(VkDevice device, VkDescriptorPool pool, VkDescriptorSetLayout layout);

// `mip`: NEAREST for formats without linear filtering (depth): a LINEAR mip mode on one
// trips VUID-vkCmdDraw-mipmapMode-04770 even with one level and nearest min/mag filters.
Handle<VkSampler> make_sampler(VkDevice device, VkFilter mag, VkFilter min, VkSamplerAddressMode u,
                               VkSamplerAddressMode v, float max_lod = 0.0f,
                               VkSamplerMipmapMode mip = VK_SAMPLER_MIPMAP_MODE_LINEAR);

void write_buffer_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                             VkBuffer buffer, VkDeviceSize size, VkDeviceSize offset = 0);
void write_image_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, uint32_t element,
                            VkImageView view, VkSampler sampler);
// Any image descriptor: storage images (no sampler, GENERAL layout) as well as sampled ones.
void write_image_descriptor(VkDevice device, VkDescriptorSet set, uint32_t binding, VkDescriptorType type,
                            VkImageView view, VkSampler sampler, VkImageLayout layout, uint32_t element = 0);

}  // namespace parallax::vk
