#include "render/vk/memory.hpp"

#include "render/vk/check.hpp"

namespace parallax::vk {
namespace {

Handle<VkDeviceMemory> allocate(VulkanContext& ctx, const VkMemoryRequirements& req, VkMemoryPropertyFlags flags) {
    VkMemoryAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = ctx.memory_type(req.memoryTypeBits, flags);
    VkDevice device = ctx.device();
    VkDeviceMemory memory;
    PX_VK(vkAllocateMemory(device, &alloc, nullptr, &memory));
    return Handle<VkDeviceMemory>(memory, [device](VkDeviceMemory m) { vkFreeMemory(device, m, nullptr); });
}

}  // namespace

Handle<VkDeviceMemory> bind_new_memory(VulkanContext& ctx, VkImage image, VkMemoryPropertyFlags flags) {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(ctx.device(), image, &req);
    Handle<VkDeviceMemory> memory = allocate(ctx, req, flags);
    PX_VK(vkBindImageMemory(ctx.device(), image, memory, 0));
    return memory;
}

Handle<VkDeviceMemory> bind_new_memory(VulkanContext& ctx, VkBuffer buffer, VkMemoryPropertyFlags flags) {
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(ctx.device(), buffer, &req);
    Handle<VkDeviceMemory> memory = allocate(ctx, req, flags);
    PX_VK(vkBindBufferMemory(ctx.device(), buffer, memory, 0));
    return memory;
}

}  // namespace parallax::vk
