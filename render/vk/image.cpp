#include "render/vk/image.hpp"

#include <algorithm>
#include <bit>

#include "render/vk/buffer.hpp"
#include "render/vk/check.hpp"
#include "render/vk/memory.hpp"

namespace parallax::vk {
namespace {

Handle<VkImageView> make_view(VkDevice device, VkImage image, const ImageInfo& info,
                              VkImageAspectFlags aspect, uint32_t first_layer, uint32_t layers) {
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = image;
    view.viewType = layers > 1 || info.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
    view.format = info.format;
    view.subresourceRange = {aspect, 0, info.mip_levels, first_layer, layers};
    VkImageView handle;
    PX_VK(vkCreateImageView(device, &view, nullptr, &handle));
    return Handle<VkImageView>(handle, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
}

}  // namespace

bool is_depth_format(VkFormat format) {
    return format == VK_FORMAT_D32_SFLOAT || format == VK_FORMAT_D16_UNORM ||
           format == VK_FORMAT_D24_UNORM_S8_UINT || format == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

Image::Image(VulkanContext& ctx, const ImageInfo& info, VkSampleCountFlagBits samples)
    : info_(info), samples_(samples) {
    VkDevice device = ctx.device();
    VkImageCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = info.format;
    create.extent = {info.extent.width, info.extent.height, 1};
    create.mipLevels = info.mip_levels;
    create.arrayLayers = info.layers;
    create.samples = samples;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = info.usage;
    create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image;
    PX_VK(vkCreateImage(device, &create, nullptr, &image));
    image_ = Handle<VkImage>(image, [device](VkImage i) { vkDestroyImage(device, i, nullptr); });

    VkMemoryPropertyFlags memory = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
    if (info.usage & VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT) {
        VkMemoryRequirements req;
        vkGetImageMemoryRequirements(device, image, &req);
        lazily_allocated_ = ctx.has_memory_type(req.memoryTypeBits, VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT);
        if (lazily_allocated_) memory = VK_MEMORY_PROPERTY_LAZILY_ALLOCATED_BIT;
    }
    memory_ = bind_new_memory(ctx, image, memory);

    view_ = make_view(device, image, info, aspect(), 0, info.layers);
    for (uint32_t layer = 0; layer < info.layers && info.layers > 1; ++layer)
        layer_views_.push_back(make_view(device, image, ImageInfo{info.format, info.extent, 1, info.mip_levels, 0},
                                         aspect(), layer, 1));
    if (info.layers == 1) layer_views_.push_back(make_view(device, image, info, aspect(), 0, 1));
}

VkImageAspectFlags Image::aspect() const {
    return is_depth_format(info_.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

void transition(VkCommandBuffer cmd, VkImage image, const VkImageSubresourceRange& range, const ImageBarrier& b) {
    VkImageMemoryBarrier2 barrier{};
    barrier.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    barrier.srcStageMask = b.src_stage;
    barrier.srcAccessMask = b.src_access;
    barrier.dstStageMask = b.dst_stage;
    barrier.dstAccessMask = b.dst_access;
    barrier.oldLayout = b.old_layout;
    barrier.newLayout = b.new_layout;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = range;
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &barrier;
    vkCmdPipelineBarrier2(cmd, &dep);
}

void transition(VkCommandBuffer cmd, const Image& image, const ImageBarrier& b) {
    transition(cmd, image.get(), {image.aspect(), 0, image.info().mip_levels, 0, image.info().layers}, b);
}

void clear_to_readable(VulkanContext& ctx, VkImage image, const VkImageSubresourceRange& range,
                       const VkClearColorValue& value) {
    const ImageBarrier to_dst{VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                              0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT};
    const ImageBarrier to_read{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                               VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                               VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                               VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        transition(cmd, image, range, to_dst);
        vkCmdClearColorImage(cmd, image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
        transition(cmd, image, range, to_read);
    });
}

namespace {

bool can_blit_linear(VulkanContext& ctx, VkFormat format) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(ctx.physical_device(), format, &props);
    const VkFormatFeatureFlags needed = VK_FORMAT_FEATURE_BLIT_SRC_BIT | VK_FORMAT_FEATURE_BLIT_DST_BIT |
                                        VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
    return (props.optimalTilingFeatures & needed) == needed;
}

uint32_t full_mip_count(uint32_t width, uint32_t height) { return std::bit_width(std::max(width, height)); }

// Level k from level k − 1 by a linear blit (for an sRGB format the blit filters in linear
// light, as the blit rules require). Level 0 arrives TRANSFER_DST; every level leaves
// TRANSFER_SRC.
void blit_mip_chain(VkCommandBuffer cmd, const Image& image) {
    const ImageBarrier dst_to_src{VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                  VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                  VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
    int32_t w = int32_t(image.info().extent.width), h = int32_t(image.info().extent.height);
    for (uint32_t level = 1; level < image.info().mip_levels; ++level) {
        transition(cmd, image.get(), {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 1, 0, 1}, dst_to_src);
        const int32_t next_w = std::max(1, w / 2), next_h = std::max(1, h / 2);
        VkImageBlit blit{};
        blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level - 1, 0, 1};
        blit.srcOffsets[1] = {w, h, 1};
        blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
        blit.dstOffsets[1] = {next_w, next_h, 1};
        vkCmdBlitImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, image.get(),
                       VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_LINEAR);
        w = next_w;
        h = next_h;
    }
    transition(cmd, image.get(), {VK_IMAGE_ASPECT_COLOR_BIT, image.info().mip_levels - 1, 1, 0, 1}, dst_to_src);
}

}  // namespace

Image upload_image(VulkanContext& ctx, VkFormat format, uint32_t width, uint32_t height,
                   const void* pixels, size_t bytes, Mips mips) {
    const bool chain = mips == Mips::Full && full_mip_count(width, height) > 1 && can_blit_linear(ctx, format);
    const uint32_t levels = chain ? full_mip_count(width, height) : 1;
    Image image(ctx, ImageInfo{format, {width, height}, 1, levels,
                               VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
                                   (chain ? VkImageUsageFlags(VK_IMAGE_USAGE_TRANSFER_SRC_BIT) : 0)});
    Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    staging.write(pixels, bytes);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        transition(cmd, image, {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                VK_ACCESS_2_TRANSFER_WRITE_BIT});
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {width, height, 1};
        vkCmdCopyBufferToImage(cmd, staging.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &copy);
        if (chain) blit_mip_chain(cmd, image);
        const VkImageLayout last = chain ? VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL : VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
        const VkAccessFlags2 last_access = chain ? VK_ACCESS_2_TRANSFER_READ_BIT : VK_ACCESS_2_TRANSFER_WRITE_BIT;
        transition(cmd, image, {last, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT,
                                last_access, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
    return image;
}

}  // namespace parallax::vk
