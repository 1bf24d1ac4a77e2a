#pragma once
// Work counters per pass from pipeline-statistics queries: one query per pass and frame,
// begun and ended around the pass outside its rendering scope (where gpu_timer.cpp writes
// its timestamps), so a multiview scope needs one query, not one per view. Counts of work,
// not of time: they do not depend on the machine's load (`parallax budget`, docs/budget.md).
// Only when asked (RendererOptions::work_counters): a normal frame creates no pool.
#include <cstdint>
#include <string>
#include <vector>

#include "render/vk/handle.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax {

struct PassCounters {
    std::string pass;
    uint64_t vertex_shader_invocations = 0;
    uint64_t clipping_primitives = 0;  // primitives that left the clipping stage (drawn)
    uint64_t fragment_shader_invocations = 0;
    uint64_t compute_shader_invocations = 0;
};

class PassStatistics {
public:
    // Throws std::runtime_error when the device has no pipeline-statistics queries.
    PassStatistics(vk::VulkanContext& ctx, uint32_t max_passes);

    void reset(VkCommandBuffer cmd);
    void begin(VkCommandBuffer cmd, const std::string& pass);
    void end(VkCommandBuffer cmd);
    // After the frame's fence: the counters of each pass, in recording order.
    std::vector<PassCounters> read();

private:
    vk::VulkanContext& ctx_;
    vk::Handle<VkQueryPool> pool_;
    uint32_t max_passes_;
    std::vector<std::string> names_;
};

}  // namespace parallax
