#include "render/graph/gpu_timer.hpp"

#include <stdexcept>

#include "render/vk/check.hpp"

namespace parallax {

GpuTimer::GpuTimer(vk::VulkanContext& ctx, uint32_t max_passes) : ctx_(ctx), max_passes_(max_passes) {
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = 2 * max_passes;
    VkQueryPool pool;
    PX_VK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool));
    VkDevice device = ctx.device();
    pool_ = vk::Handle<VkQueryPool>(pool, [device](VkQueryPool p) { vkDestroyQueryPool(device, p, nullptr); });
}

void GpuTimer::reset(VkCommandBuffer cmd) {
    names_.clear();
    vkCmdResetQueryPool(cmd, pool_, 0, 2 * max_passes_);
}

void GpuTimer::begin(VkCommandBuffer cmd, const std::string& pass) {
    if (names_.size() >= max_passes_) throw std::logic_error("GpuTimer: more passes than queries");
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 2 * static_cast<uint32_t>(names_.size()));
    names_.push_back(pass);
}

void GpuTimer::end(VkCommandBuffer cmd) {
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_,
                         2 * static_cast<uint32_t>(names_.size()) - 1);
}

std::vector<PassTime> GpuTimer::read() {
    std::vector<PassTime> times;
    if (names_.empty()) return times;
    std::vector<uint64_t> ticks(2 * names_.size());
    PX_VK(vkGetQueryPoolResults(ctx_.device(), pool_, 0, static_cast<uint32_t>(ticks.size()),
                                ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double ns_per_tick = ctx_.timestamp_period_ns();
    for (size_t i = 0; i < names_.size(); ++i) {
        uint64_t delta = ticks[2 * i + 1] >= ticks[2 * i] ? ticks[2 * i + 1] - ticks[2 * i] : 0;
        times.push_back({names_[i], static_cast<double>(delta) * ns_per_tick * 1e-6});
    }
    return times;
}

}  // namespace parallax
