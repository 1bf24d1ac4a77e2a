#include "render/graph/gpu_timer.hpp"

#include <chrono>
#include <cmath>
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
    // Null unless the context enabled VK_EXT_calibrated_timestamps (vulkan_context.cpp).
    get_calibrated_timestamps_ = reinterpret_cast<PFN_vkGetCalibratedTimestampsEXT>(
        vkGetDeviceProcAddr(ctx.device(), "vkGetCalibratedTimestampsEXT"));
    if (!get_calibrated_timestamps_) calibrate_by_submit();
}

namespace {
int64_t host_now_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
}  // namespace

// Without the extension: one timestamp written by a submitted command buffer, taken some
// time between the host reads before the submit and after the wait; the mid-point is off
// by at most half that bracket (lavapipe: tens of microseconds).
void GpuTimer::calibrate_by_submit() {
    const int64_t before = host_now_ns();
    ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
        vkCmdResetQueryPool(cmd, pool_, 0, 1);
        vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, pool_, 0);
    });
    const int64_t after = host_now_ns();
    uint64_t tick = 0;
    PX_VK(vkGetQueryPoolResults(ctx_.device(), pool_, 0, 1, sizeof tick, &tick, sizeof tick,
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    const double device_ns = static_cast<double>(tick) * ctx_.timestamp_period_ns();
    offset_ns_ = (before + after) / 2 - std::llround(device_ns);
    calibration_ = "submit";
}

void GpuTimer::calibrate() {
    if (!get_calibrated_timestamps_) return;  // keep the submit's calibration
    VkCalibratedTimestampInfoEXT infos[2]{};
    infos[0].sType = infos[1].sType = VK_STRUCTURE_TYPE_CALIBRATED_TIMESTAMP_INFO_EXT;
    infos[0].timeDomain = VK_TIME_DOMAIN_DEVICE_EXT;
    infos[1].timeDomain = VK_TIME_DOMAIN_CLOCK_MONOTONIC_EXT;
    uint64_t values[2] = {0, 0};
    uint64_t max_deviation = 0;
    PX_VK(get_calibrated_timestamps_(ctx_.device(), 2, infos, values, &max_deviation));
    offset_ns_ = static_cast<int64_t>(values[1]) - std::llround(static_cast<double>(values[0]) * ctx_.timestamp_period_ns());
    calibration_ = "VK_EXT_calibrated_timestamps";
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
    calibrate();
    auto host_ns = [&](uint64_t tick) { return offset_ns_ + std::llround(static_cast<double>(tick) * ns_per_tick); };
    for (size_t i = 0; i < names_.size(); ++i) {
        uint64_t delta = ticks[2 * i + 1] >= ticks[2 * i] ? ticks[2 * i + 1] - ticks[2 * i] : 0;
        times.push_back({names_[i], static_cast<double>(delta) * ns_per_tick * 1e-6, host_ns(ticks[2 * i]),
                         host_ns(ticks[2 * i + 1])});
    }
    return times;
}

}  // namespace parallax
