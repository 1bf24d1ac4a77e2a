#include "render/vk/cubemap.hpp"

#include <algorithm>

#include "render/vk/check.hpp"
#include "render/vk/memory.hpp"

namespace parallax::vk {
namespace {

Handle<VkImageView> make_view(VkDevice device, VkImage image, VkFormat format, VkImageViewType type,
                              uint32_t first_mip, uint32_t mips) {
    VkImageViewCreateInfo view{};
    view.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
    view.image = image;
    view.viewType = type;
    view.format = format;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, first_mip, mips, 0, 6};
    VkImageView handle;
    PX_VK(vkCreateImageView(device, &view, nullptr, &handle));
    return Handle<VkImageView>(handle, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
}

}  // namespace

Cubemap::Cubemap(VulkanContext& ctx, VkFormat format, uint32_t size, uint32_t mip_levels, VkImageUsageFlags usage)
    : format_(format), size_(size), mip_levels_(mip_levels) {
    VkDevice device = ctx.device();
    VkImageCreateInfo create{};
    create.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
    create.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
    create.imageType = VK_IMAGE_TYPE_2D;
    create.format = format;
    create.extent = {size, size, 1};
    create.mipLevels = mip_levels;
    create.arrayLayers = 6;
    create.samples = VK_SAMPLE_COUNT_1_BIT;
    create.tiling = VK_IMAGE_TILING_OPTIMAL;
    create.usage = usage;
    create.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    VkImage image;
    PX_VK(vkCreateImage(device, &create, nullptr, &image));
    image_ = Handle<VkImage>(image, [device](VkImage i) { vkDestroyImage(device, i, nullptr); });

    memory_ = bind_new_memory(ctx, image, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);

    cube_view_ = make_view(device, image, format, VK_IMAGE_VIEW_TYPE_CUBE, 0, mip_levels);
    for (uint32_t level = 0; level < mip_levels; ++level)
        mip_views_.push_back(make_view(device, image, format, VK_IMAGE_VIEW_TYPE_2D_ARRAY, level, 1));
}

void transition(VkCommandBuffer cmd, const Cubemap& cube, const ImageBarrier& b) {
    transition(cmd, cube.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, cube.mip_levels(), 0, 6}, b);
}

}  // namespace parallax::vk
