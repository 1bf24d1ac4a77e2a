#include "runtime/window/swapchain.hpp"

#include <algorithm>
#include <stdexcept>

#include "render/vk/check.hpp"

namespace parallax {
namespace {

vk::Handle<VkSemaphore> make_semaphore(VkDevice device) {
    VkSemaphoreCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO;
    VkSemaphore semaphore;
    PX_VK(vkCreateSemaphore(device, &info, nullptr, &semaphore));
    return {semaphore, [device](VkSemaphore s) { vkDestroySemaphore(device, s, nullptr); }};
}

// The panel holds sRGB-encoded bytes in a UNORM image, so the swapchain must be UNORM too
// (an _SRGB swapchain would encode them a second time). Blit converts RGBA to BGRA.
VkFormat pick_format(VkPhysicalDevice physical, VkSurfaceKHR surface) {
    uint32_t count = 0;
    PX_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, nullptr));
    std::vector<VkSurfaceFormatKHR> formats(count);
    PX_VK(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &count, formats.data()));
    for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM}) {
        VkFormatProperties props;
        vkGetPhysicalDeviceFormatProperties(physical, wanted, &props);
        if (!(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT)) continue;
        for (const auto& f : formats)
            if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return wanted;
    }
    throw std::runtime_error("window surface offers no B8G8R8A8/R8G8B8A8 UNORM format to blit to");
}

void image_barrier(VkCommandBuffer cmd, VkImage image, uint32_t layers, VkImageLayout from, VkImageLayout to,
                   VkPipelineStageFlags2 src_stage, VkAccessFlags2 src_access, VkPipelineStageFlags2 dst_stage,
                   VkAccessFlags2 dst_access) {
    VkImageMemoryBarrier2 b{};
    b.sType = VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2;
    b.srcStageMask = src_stage;
    b.srcAccessMask = src_access;
    b.dstStageMask = dst_stage;
    b.dstAccessMask = dst_access;
    b.oldLayout = from;
    b.newLayout = to;
    b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    b.image = image;
    b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers};
    VkDependencyInfo dep{};
    dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &b;
    vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace

Swapchain::Swapchain(vk::VulkanContext& ctx, VkSurfaceKHR surface) : ctx_(ctx), surface_(surface) {
    VkBool32 supported = VK_FALSE;
    PX_VK(vkGetPhysicalDeviceSurfaceSupportKHR(ctx.physical_device(), ctx.queue_family(), surface, &supported));
    if (!supported) throw std::runtime_error(ctx.device_name() + ": its graphics queue cannot present to the window");
    format_ = pick_format(ctx.physical_device(), surface);
    acquired_ = make_semaphore(ctx.device());
    VkFenceCreateInfo fence_info{};
    fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    VkFence fence;
    PX_VK(vkCreateFence(ctx.device(), &fence_info, nullptr, &fence));
    const VkDevice device = ctx.device();
    fence_ = {fence, [device](VkFence f) { vkDestroyFence(device, f, nullptr); }};
    VkCommandBufferAllocateInfo alloc{};
    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = ctx.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    PX_VK(vkAllocateCommandBuffers(device, &alloc, &cmd_));
    create();
}

Swapchain::~Swapchain() {
    vkDeviceWaitIdle(ctx_.device());
    vkFreeCommandBuffers(ctx_.device(), ctx_.command_pool(), 1, &cmd_);
}

void Swapchain::create() {
    VkSurfaceCapabilitiesKHR caps;
    PX_VK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical_device(), surface_, &caps));
    if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT))
        throw std::runtime_error("window surface images cannot be blitted to (no TRANSFER_DST usage)");
    extent_ = caps.currentExtent;
    uint32_t count = caps.minImageCount + 1;  // one to show, one queued, one to fill
    if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);

    VkSwapchainCreateInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR;
    info.surface = surface_;
    info.minImageCount = count;
    info.imageFormat = format_;
    info.imageColorSpace = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
    info.imageExtent = extent_;
    info.imageArrayLayers = 1;
    info.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
    info.preTransform = caps.currentTransform;
    info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
    info.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available; vsync'd, never tears
    info.clipped = VK_TRUE;
    info.oldSwapchain = swapchain_.get();
    const VkDevice device = ctx_.device();
    VkSwapchainKHR swapchain;
    PX_VK(vkCreateSwapchainKHR(device, &info, nullptr, &swapchain));
    swapchain_ = {swapchain, [device](VkSwapchainKHR s) { vkDestroySwapchainKHR(device, s, nullptr); }};

    PX_VK(vkGetSwapchainImagesKHR(device, swapchain, &count, nullptr));
    images_.resize(count);
    PX_VK(vkGetSwapchainImagesKHR(device, swapchain, &count, images_.data()));
    blit_done_.clear();
    for (uint32_t i = 0; i < count; ++i) blit_done_.push_back(make_semaphore(device));
    rebuild_ = false;
}

void Swapchain::blit_panels(const vk::Image& panel, VkExtent2D extent) {
    if (rebuild_) {
        vkDeviceWaitIdle(ctx_.device());
        create();
    }
    uint32_t index = 0;
    VkResult acquired = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        vkDeviceWaitIdle(ctx_.device());
        create();
        acquired = vkAcquireNextImageKHR(ctx_.device(), swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index);
    }
    if (acquired == VK_SUBOPTIMAL_KHR) rebuild_ = true;  // still presentable; rebuild after it
    else PX_VK(acquired);

    PX_VK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    PX_VK(vkBeginCommandBuffer(cmd_, &begin));
    record_blit(images_[index], panel, extent);
    PX_VK(vkEndCommandBuffer(cmd_));

    const VkPipelineStageFlags wait_stage = VK_PIPELINE_STAGE_ALL_COMMANDS_BIT;
    const VkSemaphore signal = blit_done_[index];
    const VkSemaphore wait = acquired_;
    VkSubmitInfo submit{};
    submit.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    submit.waitSemaphoreCount = 1;
    submit.pWaitSemaphores = &wait;
    submit.pWaitDstStageMask = &wait_stage;
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &cmd_;
    submit.signalSemaphoreCount = 1;
    submit.pSignalSemaphores = &signal;
    const VkFence fence = fence_;
    PX_VK(vkResetFences(ctx_.device(), 1, &fence));
    PX_VK(vkQueueSubmit(ctx_.queue(), 1, &submit, fence));
    // One frame in flight: the copy is part of the frame's cost, and `acquired_` is free
    // for the next frame once it has been waited on.
    PX_VK(vkWaitForFences(ctx_.device(), 1, &fence, VK_TRUE, UINT64_MAX));
    pending_ = true;
    pending_index_ = index;
}

void Swapchain::record_blit(VkImage target, const vk::Image& panel, VkExtent2D extent) {
    // The panel's writes were made in an earlier submit; this barrier orders the blit after
    // them (and the graph's own last barrier only covered the copy stage).
    image_barrier(cmd_, panel.get(), 2, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
    image_barrier(cmd_, target, 1, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, 0, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);
    const VkClearColorValue black{{0.0f, 0.0f, 0.0f, 1.0f}};
    const VkImageSubresourceRange whole{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdClearColorImage(cmd_, target, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &black, 1, &whole);
    image_barrier(cmd_, target, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                  VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_BLIT_BIT,
                  VK_ACCESS_2_TRANSFER_WRITE_BIT);

    // Letterbox: both eyes side by side at the largest size that keeps their aspect.
    const double fit = std::min(double(extent_.width) / (2.0 * extent.width), double(extent_.height) / extent.height);
    const auto eye_w = int32_t(fit * extent.width), eye_h = int32_t(fit * extent.height);
    const int32_t x0 = (int32_t(extent_.width) - 2 * eye_w) / 2, y0 = (int32_t(extent_.height) - eye_h) / 2;
    VkImageBlit regions[2]{};
    for (uint32_t eye = 0; eye < 2; ++eye) {
        VkImageBlit& r = regions[eye];
        r.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, eye, 1};
        r.srcOffsets[1] = {int32_t(extent.width), int32_t(extent.height), 1};
        r.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        r.dstOffsets[0] = {x0 + int32_t(eye) * eye_w, y0, 0};
        r.dstOffsets[1] = {x0 + int32_t(eye + 1) * eye_w, y0 + eye_h, 1};
    }
    // Nearest, not linear: a linear blit of a sub-rectangle reads the texels just outside
    // it, which hold a previous frame's larger panel when the panel follows the scale.
    vkCmdBlitImage(cmd_, panel.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, target,
                   VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 2, regions, VK_FILTER_NEAREST);

    // The next frame's graph barrier waits on the copy stage: chain the blit's read into it.
    image_barrier(cmd_, panel.get(), 2, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                  VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                  VK_ACCESS_2_TRANSFER_READ_BIT);
    image_barrier(cmd_, target, 1, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR,
                  VK_PIPELINE_STAGE_2_BLIT_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_NONE, 0);
}

void Swapchain::present() {
    if (!pending_) return;
    pending_ = false;
    const VkSemaphore wait = blit_done_[pending_index_];
    const VkSwapchainKHR swapchain = swapchain_;
    VkPresentInfoKHR info{};
    info.sType = VK_STRUCTURE_TYPE_PRESENT_INFO_KHR;
    info.waitSemaphoreCount = 1;
    info.pWaitSemaphores = &wait;
    info.swapchainCount = 1;
    info.pSwapchains = &swapchain;
    info.pImageIndices = &pending_index_;
    const VkResult result = vkQueuePresentKHR(ctx_.queue(), &info);
    if (result == VK_ERROR_OUT_OF_DATE_KHR || result == VK_SUBOPTIMAL_KHR) rebuild_ = true;
    else PX_VK(result);
}

}  // namespace parallax
