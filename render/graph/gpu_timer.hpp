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
    // The pass's timestamps on the host's CLOCK_MONOTONIC (steady_clock) in ns: device ticks
    // moved by a calibration (VK_EXT_calibrated_timestamps per read, else one submitted
    // timestamp bracketed by host clock reads at construction).
    int64_t begin_host_ns = 0;
    int64_t end_host_ns = 0;
};

class GpuTimer {
public:
    GpuTimer(vk::VulkanContext& ctx, uint32_t max_passes);

    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // After the frame's fence: milliseconds per pass, in recording order.
    std::vector<PassTime> read();

    // Host ns minus device ns at the last calibration, and how it was taken.
    int64_t host_minus_device_ns() const { return offset_ns_; }
    const char* calibration() const { return calibration_; }

private:
    void calibrate_by_submit();
    void calibrate();

    vk::VulkanContext& ctx_;
    vk::Handle<VkQueryPool> pool_;
    uint32_t max_passes_;
    std::vector<std::string> names_;
    PFN_vkGetCalibratedTimestampsEXT get_calibrated_timestamps_ = nullptr;  // null: not enabled
    int64_t offset_ns_ = 0;
    const char* calibration_ = "none";
};

}  // namespace parallax
