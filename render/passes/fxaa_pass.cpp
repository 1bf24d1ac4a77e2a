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

FxaaPass::FxaaPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, FxaaTarget target)
    : FullscreenPass(ctx, frame, fxaa_frag_spv, FullscreenConfig{{FullscreenInput{std::move(input)}}, sizeof(FxaaPush), {}, {}}),
      target_(std::move(target)) {}

PassIO FxaaPass::declare() const {
    PassIO io;
    io.sampled = {input()};
    io.color.push_back({target_.output, {kDisplayColorFormat, SizeClass::Render, 2, target_.fixed_extent},
                        std::nullopt});  // every pixel written
    return io;
}

std::vector<uint8_t> FxaaPass::push_constants(const PassContext& ctx) const {
    // A fixed-size image is rendered whole (the viewport); the eye images' rendered part
    // is the governor's scale of them.
    const VkExtent2D rendered = target_.fixed_extent ? ctx.extent : ctx.render;
    return push_bytes(FxaaPush{ctx.eye_base, 0, {rendered.width, rendered.height}});
}

}  // namespace parallax
