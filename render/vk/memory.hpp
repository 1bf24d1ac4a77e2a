#pragma once
// One dedicated allocation per buffer or image, bound at offset 0: a frame here holds a
// few dozen resources, so a sub-allocator would add code without saving anything.
#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::vk {

Handle<VkDeviceMemory> bind_new_memory(VulkanContext& ctx, VkImage image, VkMemoryPropertyFlags flags);
Handle<VkDeviceMemory> bind_new_memory(VulkanContext& ctx, VkBuffer buffer, VkMemoryPropertyFlags flags);

}  // namespace parallax::vk
