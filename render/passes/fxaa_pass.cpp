#include "render/passes/fxaa_pass.hpp"

#include <cstring>

#include "render/passes/composite_pass.hpp"
#include "shaders/fxaa.frag.spv.h"

namespace parallax {
namespace {

struct FxaaPush {
    uint32_t eye_base;
    uint32_t pad;
    uint32_t render_extent[2];
};

}  // namespace

FxaaPass::FxaaPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input)
    : FullscreenPass(ctx, frame, fxaa_frag_spv, FullscreenConfig{{FullscreenInput{std::move(input)}}, sizeof(FxaaPush), {}, {}}) {}

PassIO FxaaPass::declare() const {
    PassIO io;
    io.sampled = {input()};
    io.color.push_back({kFxaaImage, {kDisplayColorFormat, SizeClass::Render, 2}, std::nullopt});  // every pixel written
    return io;
}

std::vector<uint8_t> FxaaPass::push_constants(const PassContext& ctx) const {
    const FxaaPush push{ctx.eye_base, 0, {ctx.render.width, ctx.render.height}};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
