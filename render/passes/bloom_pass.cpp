#include "render/passes/bloom_pass.hpp"

#include <cstring>

#include "shaders/bloom_blur.frag.spv.h"
#include "shaders/bloom_bright.frag.spv.h"

namespace parallax {
namespace {

struct BrightPush {
    uint32_t eye_base;
    float threshold;
    float key;
    uint32_t pad;
    uint32_t render_extent[2];
};

struct BlurPush {
    uint32_t eye_base;
    float sigma_deg;
    float strength;
    uint32_t pad;
    uint32_t render_extent[2];
};

GraphImageDesc bloom_desc() {
    GraphImageDesc desc{kGlareFormat, SizeClass::Render, 2};
    desc.divisor = kBloomDivisor;
    return desc;
}

const char* blur_input(BloomBlurPass::Axis axis) { return axis == BloomBlurPass::Axis::X ? "bloom_bright" : "bloom_blur_x"; }
const char* blur_output(BloomBlurPass::Axis axis) { return axis == BloomBlurPass::Axis::X ? "bloom_blur_x" : kGlareImage; }

}  // namespace

GraphImageDesc glare_image_desc() { return bloom_desc(); }

BloomBrightPass::BloomBrightPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                                 const BloomEffect& bloom, const std::optional<TonemapEffect>& tonemap,
                                 VkImageView exposure_standin)
    : FullscreenPass(ctx, frame, bloom_bright_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"exposure", exposure_standin}},
                                      sizeof(BrightPush),
                                      {tonemap ? 1u : 0u},
                                      {}}),
      bloom_(bloom),
      tonemap_(tonemap) {}

PassIO BloomBrightPass::declare() const {
    PassIO io;
    io.sampled = {input()};
    if (tonemap_) io.sampled.push_back("exposure");
    io.color.push_back({"bloom_bright", bloom_desc(), std::array<float, 4>{0, 0, 0, 0}});
    return io;
}

std::vector<uint8_t> BloomBrightPass::push_constants(const PassContext& ctx) const {
    return push_bytes(BrightPush{ctx.eye_base, bloom_.threshold, tonemap_ ? tonemap_->key : 0.0f, 0,
                               {ctx.render.width, ctx.render.height}});
}

BloomBlurPass::BloomBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, const BloomEffect& bloom, Axis axis)
    : FullscreenPass(ctx, frame, bloom_blur_frag_spv,
                     FullscreenConfig{{FullscreenInput{blur_input(axis)}},
                                      sizeof(BlurPush),
                                      {uint32_t(bloom.taps), bloom.importance_sampled ? 1u : 0u, uint32_t(axis)},
                                      {}}),
      bloom_(bloom),
      axis_(axis) {}

PassIO BloomBlurPass::declare() const {
    PassIO io;
    io.sampled = {input()};
    io.color.push_back({blur_output(axis_), bloom_desc(), std::array<float, 4>{0, 0, 0, 0}});
    return io;
}

std::vector<uint8_t> BloomBlurPass::push_constants(const PassContext& ctx) const {
    const float strength = axis_ == Axis::Y ? bloom_.strength : 1.0f;
    return push_bytes(BlurPush{ctx.eye_base, bloom_.sigma_deg, strength, 0, {ctx.render.width, ctx.render.height}});
}

}  // namespace parallax
