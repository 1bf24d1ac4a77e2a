#include "render/vk/buffer.hpp"

#include <algorithm>

#include "render/vk/check.hpp"
#include "render/vk/memory.hpp"

namespace parallax::vk {

Buffer::Buffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use)
    : size_(size) {
    VkDevice device = ctx.device();
    VkBufferCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
    info.size = std::max<VkDeviceSize>(size, 4);
    info.usage = usage;
    VkBuffer buffer;
    PX_VK(vkCreateBuffer(device, &info, nullptr, &buffer));
    buffer_ = Handle<VkBuffer>(buffer, [device](VkBuffer b) { vkDestroyBuffer(device, b, nullptr); });

    const VkMemoryPropertyFlags flags = use == MemoryUse::HostVisible
                                            ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                            : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    memory_ = bind_new_memory(ctx, buffer, flags);
    if (use == MemoryUse::HostVisible) PX_VK(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_));
}

Buffer upload_buffer(VulkanContext& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage) {
    Buffer staging(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    if (size > 0) staging.write(data, size);
    Buffer buffer(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal);
    if (size > 0) {
        ctx.submit_and_wait([&](VkCommandBuffer cmd) {
            VkBufferCopy copy{0, 0, size};
            vkCmdCopyBuffer(cmd, staging.get(), buffer.get(), 1, &copy);
        });
    }
    return buffer;
}

}  // namespace parallax::vk
