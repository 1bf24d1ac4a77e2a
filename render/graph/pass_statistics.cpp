#include "render/graph/pass_statistics.hpp"

#include <stdexcept>

#include "render/vk/check.hpp"

namespace parallax {
namespace {

// The order of the results is the order of the bits (lowest first), whatever the order
// they are listed in here.
constexpr VkQueryPipelineStatisticFlags kStatistics =
    VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT | VK_QUERY_PIPELINE_STATISTIC_CLIPPING_PRIMITIVES_BIT |
    VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT |
    VK_QUERY_PIPELINE_STATISTIC_COMPUTE_SHADER_INVOCATIONS_BIT;
constexpr uint32_t kValuesPerQuery = 4;

}  // namespace

PassStatistics::PassStatistics(vk::VulkanContext& ctx, uint32_t max_passes) : ctx_(ctx), max_passes_(max_passes) {
    if (!ctx.pipeline_statistics())
        throw std::runtime_error(ctx.device_name() + ": no pipeline-statistics queries (pipelineStatisticsQuery)");
    VkQueryPoolCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO;
    info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    info.queryCount = max_passes;
    info.pipelineStatistics = kStatistics;
    VkQueryPool pool;
    PX_VK(vkCreateQueryPool(ctx.device(), &info, nullptr, &pool));
    VkDevice device = ctx.device();
    pool_ = vk::Handle<VkQueryPool>(pool, [device](VkQueryPool p) { vkDestroyQueryPool(device, p, nullptr); });
}

void PassStatistics::reset(VkCommandBuffer cmd) {
    names_.clear();
    vkCmdResetQueryPool(cmd, pool_, 0, max_passes_);
}

void PassStatistics::begin(VkCommandBuffer cmd, const std::string& pass) {
    if (names_.size() >= max_passes_) throw std::logic_error("PassStatistics: more passes than queries");
    vkCmdBeginQuery(cmd, pool_, static_cast<uint32_t>(names_.size()), 0);
    names_.push_back(pass);
}

void PassStatistics::end(VkCommandBuffer cmd) { vkCmdEndQuery(cmd, pool_, static_cast<uint32_t>(names_.size()) - 1); }

std::vector<PassCounters> PassStatistics::read() {
    std::vector<PassCounters> counters;
    if (names_.empty()) return counters;
    std::vector<uint64_t> values(kValuesPerQuery * names_.size());
    PX_VK(vkGetQueryPoolResults(ctx_.device(), pool_, 0, static_cast<uint32_t>(names_.size()),
                                values.size() * sizeof(uint64_t), values.data(), kValuesPerQuery * sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    for (size_t i = 0; i < names_.size(); ++i) {
        const uint64_t* v = &values[kValuesPerQuery * i];
        counters.push_back({names_[i], v[0], v[1], v[2], v[3]});
    }
    return counters;
}

}  // namespace parallax
