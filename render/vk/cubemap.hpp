#pragma once
// A cube image (six layers, +X −X +Y −Y +Z −Z in Vulkan's face order) with a mip chain:
// one cube view over every mip for sampling, and one 2D-array view per mip (six layers)
// for compute shaders that write or read single texels of that level.
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/image.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::vk {

class Cubemap {
public:
    Cubemap() = default;
    Cubemap(VulkanContext& ctx, VkFormat format, uint32_t size, uint32_t mip_levels, VkImageUsageFlags usage);

    VkImage get() const { return image_; }
    VkImageView cube_view() const { return cube_view_; }
    VkImageView mip_view(uint32_t level) const { return mip_views_[level]; }
    VkFormat format() const { return format_; }
    uint32_t size(uint32_t level = 0) const { return std::max(size_ >> level, 1u); }
    uint32_t mip_levels() const { return mip_levels_; }
    bool valid() const { return image_.get() != VK_NULL_HANDLE; }

private:
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    uint32_t size_ = 0, mip_levels_ = 0;
    Handle<VkDeviceMemory> memory_;
    Handle<VkImage> image_;
    Handle<VkImageView> cube_view_;
    std::vector<Handle<VkImageView>> mip_views_;
};

// One layout transition of every face and mip (synchronization2 masks).
void transition(VkCommandBuffer cmd, const Cubemap& cube, const ImageBarrier& barrier);

}  // namespace parallax::vk
