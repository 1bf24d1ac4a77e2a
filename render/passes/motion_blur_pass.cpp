#include "render/passes/motion_blur_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/passes/dof_pass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/velocity_pass.hpp"
#include "shaders/motion_blur.frag.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/motion_blur.frag.
struct MotionBlurPush {
    uint32_t eye_base;
    float shutter;
    uint32_t moved;
    uint32_t pad;
    uint32_t render_extent[2];
};

}  // namespace

float shutter_fraction(double exposure_s, double dt_s) {
    if (!(dt_s > 0.0) || !(exposure_s > 0.0)) return 0.0f;
    return float(std::min(1.0, exposure_s / dt_s));
}

MotionBlurPass::MotionBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                               const MotionBlurEffect& blur, bool input_is_half)
    : FullscreenPass(ctx, frame, motion_blur_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"depth", VK_NULL_HANDLE, true},
                                       FullscreenInput{kObjectVelocityImage, VK_NULL_HANDLE, true}},
                                      sizeof(MotionBlurPush),
                                      {uint32_t(blur.samples), blur.head_motion ? 1u : 0u, input_is_half ? 1u : 0u},
                                      {}}),
      blur_(blur) {}

PassIO MotionBlurPass::declare() const {
    PassIO io;
    io.sampled = {input(), "depth", kObjectVelocityImage};
    GraphImageDesc desc{kHdrColorFormat, SizeClass::Render, 2};
    desc.divisor = kCameraBlurDivisor;
    io.color.push_back({kMotionBlurImage, desc, std::nullopt});
    return io;
}

std::vector<uint8_t> MotionBlurPass::push_constants(const PassContext& ctx) const {
    const MotionBlurPush push{ctx.eye_base, shutter_, moved_ ? 1u : 0u, 0, {ctx.render.width, ctx.render.height}};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
