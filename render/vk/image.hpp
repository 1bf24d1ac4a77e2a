#pragma once
// A 2D (array) image with its memory, a view of all layers and a view per layer
// (multiview renders to the array view; the two-pass fallback to one layer at a time).
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::vk {

struct ImageInfo {
    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    VkExtent2D extent{1, 1};
    uint32_t layers = 1;
    uint32_t mip_levels = 1;
    VkImageUsageFlags usage = 0;
};

class Image {
public:
    Image() = default;
    // `samples` > 1: a multisampled attachment (one mip). With TRANSIENT_ATTACHMENT in the
    // usage its memory is lazily allocated where the device offers such memory (a tiler
    // then never backs it), device-local otherwise.
    Image(VulkanContext& ctx, const ImageInfo& info, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

    VkImage get() const { return image_; }
    VkImageView view() const { return view_; }
    VkImageView layer_view(uint32_t layer) const { return layer_views_[layer]; }
    const ImageInfo& info() const { return info_; }
    VkImageAspectFlags aspect() const;
    VkSampleCountFlagBits samples() const { return samples_; }
    bool lazily_allocated() const { return lazily_allocated_; }

private:
    ImageInfo info_;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    bool lazily_allocated_ = false;
    Handle<VkDeviceMemory> memory_;
    Handle<VkImage> image_;
    Handle<VkImageView> view_;
    std::vector<Handle<VkImageView>> layer_views_;
};

bool is_depth_format(VkFormat format);

// One layout transition of all subresources with synchronization2 masks.
struct ImageBarrier {
    VkImageLayout old_layout;
    VkImageLayout new_layout;
    VkPipelineStageFlags2 src_stage;
    VkAccessFlags2 src_access;
    VkPipelineStageFlags2 dst_stage;
    VkAccessFlags2 dst_access;
};
void transition(VkCommandBuffer cmd, const Image& image, const ImageBarrier& barrier);
// The same for an explicit subresource range (cubemaps, single mips).
void transition(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, const ImageBarrier& barrier);

// Clears `range` of a freshly created image to `value` and leaves it shader-readable: the
// stand-ins that keep a descriptor valid when nothing produces its image.
void clear_to_readable(VulkanContext& ctx, VkImage image, const VkImageSubresourceRange& range,
                       const VkClearColorValue& value);

// Uploads RGBA8 / RGBA32F pixels into layer 0, mip 0 and leaves the image shader-readable.
// With `Mips::Full` (material textures) the image gets a whole mip chain down to 1×1, each
// level a linear 2:1 blit of the one above; a format the device cannot blit linearly keeps
// its one level.
enum class Mips { None, Full };
Image upload_image(VulkanContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                   const void* pixels, size_t bytes, Mips mips = Mips::None);

}  // namespace parallax::vk
