#include "render/passes/luminance_pass.hpp"

#include <cstring>

#include "shaders/luminance.frag.spv.h"

namespace parallax {
namespace {

struct LuminancePush {
    uint32_t eye_base;
    float center_weight;
    uint32_t render_extent[2];
};

}  // namespace

LuminancePass::LuminancePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                             float center_weight)
    : FullscreenPass(ctx, frame, luminance_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}},
                                      sizeof(LuminancePush),
                                      {center_weight > 0.0f ? 1u : 0u},  // shaders/luminance.frag kCentreWeighted
                                      {}}),
      center_weight_(center_weight) {}

PassIO LuminancePass::declare() const {
    PassIO io;
    io.sampled = {input()};
    GraphImageDesc desc{kLogLuminanceFormat, SizeClass::Render, 2};
    desc.divisor = kLuminanceDivisor;
    io.color.push_back({"log_luminance", desc, std::array<float, 4>{0, 0, 0, 0}});
    return io;
}

std::vector<uint8_t> LuminancePass::push_constants(const PassContext& ctx) const {
    const LuminancePush push{ctx.eye_base, center_weight_, {ctx.render.width, ctx.render.height}};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
