#pragma once
// A FIFO swapchain on the window's surface that shows the renderer's panel image: both
// layers (eyes) blitted side by side, letterboxed to keep their aspect. One frame in
// flight, as in the rest of the frame loop: blit_panels() acquires an image, blits and
// waits for the copy; present() queues it. Out-of-date swapchains are rebuilt in place.
#include <cstdint>
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/image.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax {

class Swapchain {
public:
    // Throws std::runtime_error when the device's queue cannot present to the surface or
    // the surface offers no 8-bit UNORM format that can be blitted to.
    Swapchain(vk::VulkanContext& ctx, VkSurfaceKHR surface);
    ~Swapchain();
    Swapchain(const Swapchain&) = delete;
    Swapchain& operator=(const Swapchain&) = delete;

    // `panel` in TRANSFER_SRC_OPTIMAL (StereoRenderer::panel_image after composite); its
    // `extent` per layer is what was drawn. Leaves it in TRANSFER_SRC_OPTIMAL.
    void blit_panels(const vk::Image& panel, VkExtent2D extent);
    // Queues the image blitted last (vkQueuePresentKHR). Does nothing when none is pending.
    void present();

    VkExtent2D extent() const { return extent_; }
    VkFormat format() const { return format_; }
    size_t image_count() const { return images_.size(); }

private:
    void create();
    void record_blit(VkImage target, const vk::Image& panel, VkExtent2D extent);

    vk::VulkanContext& ctx_;
    VkSurfaceKHR surface_;
    VkFormat format_ = VK_FORMAT_UNDEFINED;
    VkExtent2D extent_{};
    vk::Handle<VkSwapchainKHR> swapchain_;
    std::vector<VkImage> images_;
    // One "blit done" semaphore per image: a present may still wait on the one of an image
    // until that image is acquired again.
    std::vector<vk::Handle<VkSemaphore>> blit_done_;
    vk::Handle<VkSemaphore> acquired_;
    vk::Handle<VkFence> fence_;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    bool pending_ = false;
    uint32_t pending_index_ = 0;
    bool rebuild_ = false;
};

}  // namespace parallax
