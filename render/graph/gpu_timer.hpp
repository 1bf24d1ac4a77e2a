#pragma once
// GPU time per pass from timestamp queries: one begin/end pair per pass and frame.
#include <string>
#include <utility>
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax {

struct PassTime {
    std::string pass;
    double gpu_ms = 0.0;
};

class GpuTimer {
public:
    GpuTimer(vk::VulkanContext& ctx, uint32_t max_passes);

    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // After the frame's fence: milliseconds per pass, in recording order.
    std::vector<PassTime> read();

private:
    vk::VulkanContext& ctx_;
    vk::Handle<VkQueryPool> pool_;
    uint32_t max_passes_;
    std::vector<std::string> names_;
};

}  // namespace parallax
