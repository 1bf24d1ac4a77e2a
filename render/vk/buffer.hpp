#pragma once
// A VkBuffer with its own memory. Host-visible buffers stay mapped for their lifetime.
#include <cstddef>
#include <cstring>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::vk {

enum class MemoryUse { DeviceLocal, HostVisible };

class Buffer {
public:
    Buffer() = default;
    Buffer(VulkanContext& ctx, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);

    VkBuffer get() const { return buffer_; }
    VkDeviceSize size() const { return size_; }
    void* mapped() const { return mapped_; }
    void write(const void* data, size_t bytes, size_t offset = 0) const {
        std::memcpy(static_cast<char*>(mapped_) + offset, data, bytes);
    }

private:
    Handle<VkDeviceMemory> memory_;
    Handle<VkBuffer> buffer_;
    VkDeviceSize size_ = 0;
    void* mapped_ = nullptr;
};

// A device-local buffer filled once through a staging copy (vertices, indices, materials).
Buffer upload_buffer(VulkanContext& ctx, const void* data, VkDeviceSize size, VkBufferUsageFlags usage);

}  // namespace parallax::vk
