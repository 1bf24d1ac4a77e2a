#include "render/passes/ao_pass.hpp"

#include <cstring>

#include "render/passes/ao_depth_pass.hpp"
#include "render/passes/ao_kernel.hpp"
#include "render/passes/block_sum_pass.hpp"
#include "render/passes/composite_pass.hpp"  // make_sampled_standin
#include "shaders/ao.frag.spv.h"
#include "shaders/ao.vert.spv.h"
#include "shaders/ao_packed.frag.spv.h"
#include "shaders/ao_bleeding.frag.spv.h"
#include "shaders/ao_history.frag.spv.h"
#include "shaders/ao_inset.frag.spv.h"
#include "shaders/ao_upsample.frag.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/ao.frag.
struct AoPush {
    uint32_t eye_base;
    float radius;
    float alpha;
    float inv_alpha;
    float bias_radius;
    float bias_depth;
    float far_m;
    uint32_t pad;
    uint32_t render_extent[2];
};

// Mirrors `Params` in shaders/ao_upsample.frag.
struct AoUpsamplePush {
    uint32_t eye_base;
    float far_m;
    float same_fraction;
    uint32_t pad;
    uint32_t render_extent[2];
    uint32_t extent[2];
};

// Mirrors `Params` in shaders/ao_inset.frag.
struct AoInsetPush {
    uint32_t eye_base;
    uint32_t pad[1];
    uint32_t render_extent[2];
    uint32_t inset_extent[2];
    uint32_t pad2[2];
    glm::vec4 field_from_inset[2];
};

bool bleeding(const AoEffect& ao) { return ao.indirect == AoIndirect::Bleeding; }

GraphImageDesc fraction_desc(VkFormat format, int divisor) {
    GraphImageDesc desc{format, SizeClass::Render, 2};
    desc.divisor = uint32_t(divisor);
    return desc;
}

std::vector<FullscreenInput> ao_inputs(const AoEffect& ao) {
    std::vector<FullscreenInput> inputs{FullscreenInput{kAoDepthImage, VK_NULL_HANDLE, true}};
    if (bleeding(ao)) inputs.push_back(FullscreenInput{kAoHistoryImage, VK_NULL_HANDLE, true});
    return inputs;
}

// `AoKernel` in shaders/ao.glsl, past the inputs (depth, and the history with bleeding).
constexpr uint32_t kAoKernelBinding = 3;

vk::Buffer kernel_buffer(vk::VulkanContext& ctx, const AoEffect& ao) {
    const std::vector<glm::vec4> points =
        ao_kernel(ao_kernel_total(uint32_t(ao.samples), uint32_t(ao.block)), ao.alpha);
    const VkDeviceSize bytes = points.size() * sizeof(glm::vec4);
    vk::Buffer buffer(ctx, bytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::HostVisible);
    buffer.write(points.data(), bytes);
    return buffer;
}

// Bleeding runs at full size only (StereoRenderer::add_ao_passes).
std::span<const uint32_t> ao_shader(const AoEffect& ao) {
    if (bleeding(ao)) return ao_bleeding_frag_spv;
    return ao_packed_texels(ao) ? std::span<const uint32_t>(ao_packed_frag_spv) : std::span<const uint32_t>(ao_frag_spv);
}

}  // namespace

bool ao_block_sum(const AoEffect& ao) { return ao.pattern == ShaftsPattern::Interleaved && ao.block > 1; }

bool ao_packed_texels(const AoEffect& ao) { return ao.divisor > 1 || (ao_block_sum(ao) && !bleeding(ao)); }

std::string ao_sum_output(const AoEffect& ao) { return ao.divisor > 1 ? kAoEstimateImage : kAoImage; }

std::string ao_pass_output(const AoEffect& ao) { return ao_block_sum(ao) ? kAoSamplesImage : ao_sum_output(ao); }

AoPass::AoPass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao)
    : AoPass(ctx, frame, ao, kernel_buffer(ctx, ao)) {}

AoPass::AoPass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao, vk::Buffer kernel)
    : FullscreenPass(ctx, frame,
                     ao_shader(ao),
                     FullscreenConfig{ao_inputs(ao),
                                      sizeof(AoPush),
                                      {uint32_t(ao.samples), uint32_t(ao.block), pattern_constant(ao.pattern),
                                       uint32_t(ao.divisor), ao.method == AoMethod::Raymarch ? 1u : 0u},
                                      ao_vert_spv,
                                      FullscreenUniform{kAoKernelBinding, kernel.get(), kernel.size()}}),
      ao_(ao),
      kernel_(std::move(kernel)) {}

PassIO AoPass::declare() const {
    PassIO io;
    io.sampled = {kAoDepthImage};
    io.color.push_back({ao_pass_output(ao_), fraction_desc(ao_packed_texels(ao_) ? kAoPackedFormat : kAoFormat, ao_.divisor),
                        std::nullopt});  // every texel is written
    if (bleeding(ao_)) {
        io.sampled.push_back(kAoHistoryImage);  // read before this frame's ao_history: the previous frame
        io.color.push_back({ao_block_sum(ao_) ? kAoBleedSamplesImage : kAoBleedingImage,
                            GraphImageDesc{kAoBleedingFormat, SizeClass::Render, 2}, std::nullopt});
    }
    return io;
}

std::vector<uint8_t> AoPass::push_constants(const PassContext& ctx) const {
    return push_bytes(AoPush{ctx.eye_base, ao_.radius_m, ao_.alpha, 1.0f / ao_.alpha, kAoBiasRadius, kAoBiasDepth,
                           kAoFarM, 0u, {ctx.render.width, ctx.render.height}});
}

AoHistoryPass::AoHistoryPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string color)
    : FullscreenPass(ctx, frame, ao_history_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(color), VK_NULL_HANDLE, true},
                                       FullscreenInput{"depth", VK_NULL_HANDLE, true}},
                                      2 * sizeof(uint32_t),
                                      {},
                                      {}}) {}

PassIO AoHistoryPass::declare() const {
    PassIO io;
    io.sampled = {input(), "depth"};
    GraphImageDesc desc{kAoBleedingFormat, SizeClass::Render, 2};
    desc.history = true;
    io.color.push_back({kAoHistoryImage, desc, std::nullopt});
    return io;
}

std::vector<uint8_t> AoHistoryPass::push_constants(const PassContext& ctx) const {
    struct {
        uint32_t eye_base;
        float far_m;
    } push{ctx.eye_base, kAoFarM};  // mirrors `Params` in shaders/ao_history.frag
    return push_bytes(push);
}

AoUpsamplePass::AoUpsamplePass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao)
    : FullscreenPass(ctx, frame, ao_upsample_frag_spv,
                     FullscreenConfig{{FullscreenInput{kAoEstimateImage, VK_NULL_HANDLE, true},
                                       FullscreenInput{kAoDepthImage, VK_NULL_HANDLE, true}},
                                      sizeof(AoUpsamplePush),
                                      {uint32_t(ao.divisor)},
                                      {}}),
      ao_(ao) {}

PassIO AoUpsamplePass::declare() const {
    PassIO io;
    io.sampled = {kAoEstimateImage, kAoDepthImage};
    io.color.push_back({kAoImage, fraction_desc(kAoFormat, 1), std::nullopt});
    return io;
}

std::vector<uint8_t> AoUpsamplePass::push_constants(const PassContext& ctx) const {
    const VkExtent2D estimate = fraction_of(ctx.render, uint32_t(ao_.divisor));
    return push_bytes(AoUpsamplePush{ctx.eye_base, kAoFarM, kBlockSumSameSurface, 0u,
                                   {ctx.render.width, ctx.render.height}, {estimate.width, estimate.height}});
}

AoInsetPass::AoInsetPass(vk::VulkanContext& ctx, const FrameResources& frame, VkExtent2D extent,
                         const std::array<glm::vec4, 2>& field_from_inset, bool bleeding)
    : AoInsetPass(ctx, frame, extent, field_from_inset, bleeding, make_sampled_standin(ctx, 2)) {}

AoInsetPass::AoInsetPass(vk::VulkanContext& ctx, const FrameResources& frame, VkExtent2D extent,
                         const std::array<glm::vec4, 2>& field_from_inset, bool bleeding, vk::Image standin)
    : FullscreenPass(ctx, frame, ao_inset_frag_spv,
                     FullscreenConfig{{FullscreenInput{kAoImage, VK_NULL_HANDLE, true},
                                       FullscreenInput{bleeding ? kAoBleedingImage : "", standin.view(), true}},
                                      sizeof(AoInsetPush),
                                      {bleeding ? 1u : 0u},
                                      {}}),
      bleeding_standin_(std::move(standin)),
      extent_(extent),
      field_from_inset_(field_from_inset),
      bleeding_(bleeding) {}

PassIO AoInsetPass::declare() const {
    PassIO io;
    io.sampled = {kAoImage};
    io.color.push_back({kAoInsetImage, GraphImageDesc{kAoFormat, SizeClass::Render, 2, extent_}, std::nullopt});
    if (bleeding_) {
        io.sampled.push_back(kAoBleedingImage);
        io.color.push_back({kAoBleedingInsetImage, GraphImageDesc{kAoBleedingFormat, SizeClass::Render, 2, extent_},
                            std::nullopt});
    }
    return io;
}

void AoInsetPass::set_inset(VkExtent2D extent, const std::array<glm::vec4, 2>& field_from_inset) {
    extent_ = extent;
    field_from_inset_ = field_from_inset;
}

std::vector<uint8_t> AoInsetPass::push_constants(const PassContext& ctx) const {
    return push_bytes(AoInsetPush{ctx.eye_base, {0u}, {ctx.render.width, ctx.render.height},
                                  {ctx.extent.width, ctx.extent.height}, {0u, 0u},
                                  {field_from_inset_[0], field_from_inset_[1]}});
}

}  // namespace parallax
