#include "render/passes/block_sum_pass.hpp"

#include <cstring>

#include "shaders/block_sum.frag.spv.h"
#include "shaders/packed_sum_x.frag.spv.h"
#include "shaders/packed_sum_y.frag.spv.h"
#include "shaders/packed_sum_y_value_weight.frag.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/block_sum.frag.
struct BlockSumPush {
    uint32_t eye_base;
    float far_m;
    float same_fraction;
    uint32_t pad;
    uint32_t render_extent[2];
    uint32_t extent[2];
};

std::span<const uint32_t> block_sum_shader(BlockSumTexels texels, BlockSumPass::Axis axis) {
    if (texels == BlockSumTexels::ValueWeight) return block_sum_frag_spv;
    if (axis == BlockSumPass::Axis::X) return packed_sum_x_frag_spv;
    return texels == BlockSumTexels::Packed ? std::span<const uint32_t>(packed_sum_y_frag_spv)
                                            : std::span<const uint32_t>(packed_sum_y_value_weight_frag_spv);
}

// Packed texels carry their depths: only (value, weight) texels read `depth` (binding 2).
std::vector<FullscreenInput> block_sum_inputs(const BlockSumConfig& config) {
    std::vector<FullscreenInput> inputs{FullscreenInput{config.input, VK_NULL_HANDLE, true}};
    if (config.texels == BlockSumTexels::ValueWeight) inputs.push_back(FullscreenInput{config.depth, VK_NULL_HANDLE, true});
    return inputs;
}

}  // namespace

BlockSumPass::BlockSumPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string name,
                           const BlockSumConfig& config, Axis axis)
    : FullscreenPass(ctx, frame, block_sum_shader(config.texels, axis),
                     FullscreenConfig{block_sum_inputs(config),
                                      sizeof(BlockSumPush),
                                      {uint32_t(config.block), axis == Axis::Y ? 1u : 0u, uint32_t(config.divisor)},
                                      {}}),
      name_(std::move(name)),
      config_(config) {}

PassIO BlockSumPass::declare() const {
    PassIO io;
    io.sampled = {config_.input};
    if (config_.texels == BlockSumTexels::ValueWeight) io.sampled.push_back(config_.depth);
    GraphImageDesc desc{config_.format, SizeClass::Render, 2};
    desc.divisor = uint32_t(config_.divisor);
    io.color.push_back({config_.output, desc, std::nullopt});  // every rendered texel is written
    return io;
}

std::vector<uint8_t> BlockSumPass::push_constants(const PassContext& ctx) const {
    const BlockSumPush push{ctx.eye_base, config_.far_m, kBlockSumSameSurface, 0u,
                            {ctx.render.width, ctx.render.height}, {ctx.extent.width, ctx.extent.height}};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
