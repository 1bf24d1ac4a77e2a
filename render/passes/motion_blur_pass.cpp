#include "render/passes/motion_blur_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/passes/composite_pass.hpp"  // make_sampled_standin
#include "render/passes/dof_pass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/motion_history_pass.hpp"
#include "render/passes/motion_tiles_pass.hpp"
#include "render/passes/velocity_pass.hpp"
#include "shaders/motion_blur.frag.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/motion_blur.frag.
struct MotionBlurPush {
    uint32_t eye_base;
    float shutter;
    uint32_t moved;
    float history_weight;
    uint32_t render_extent[2];
};

}  // namespace

float shutter_fraction(double exposure_s, double dt_s) {
    if (!(dt_s > 0.0) || !(exposure_s > 0.0)) return 0.0f;
    return float(std::min(1.0, exposure_s / dt_s));
}

MotionBlurPass::MotionBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                               const MotionBlurEffect& blur, bool input_is_half, bool accumulate)
    : MotionBlurPass(ctx, frame, std::move(input), blur, input_is_half, accumulate, make_sampled_standin(ctx, 2)) {}

MotionBlurPass::MotionBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                               const MotionBlurEffect& blur, bool input_is_half, bool accumulate,
                               vk::Image history_standin)
    : FullscreenPass(ctx, frame, motion_blur_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"depth", VK_NULL_HANDLE, true},
                                       FullscreenInput{kObjectVelocityImage, VK_NULL_HANDLE, true},
                                       FullscreenInput{accumulate ? kMotionHistoryImage : "", history_standin.view(),
                                                       true},
                                       FullscreenInput{kMotionNeighboursImage, VK_NULL_HANDLE, true}},
                                      sizeof(MotionBlurPush),
                                      {uint32_t(blur.samples), blur.head_motion ? 1u : 0u, input_is_half ? 1u : 0u,
                                       accumulate ? 1u : 0u, kMotionTile},
                                      {}}),
      history_standin_(std::move(history_standin)),
      blur_(blur),
      accumulate_(accumulate) {}

void MotionBlurPass::set_frame_interval(double dt_s) {
    shutter_ = shutter_fraction(blur_.exposure_s, dt_s);
    history_weight_ = accumulate_ ? history_weight(blur_.exposure_s, dt_s) : 0.0f;
}

PassIO MotionBlurPass::declare() const {
    PassIO io;
    io.sampled = {input(), "depth", kObjectVelocityImage, kMotionNeighboursImage};
    if (accumulate_) io.sampled.push_back(kMotionHistoryImage);  // read before motion_history: the previous frame
    GraphImageDesc desc{kHdrColorFormat, SizeClass::Render, 2};
    desc.divisor = kCameraBlurDivisor;
    io.color.push_back({kMotionBlurImage, desc, std::nullopt});
    return io;
}

std::vector<uint8_t> MotionBlurPass::push_constants(const PassContext& ctx) const {
    return push_bytes(MotionBlurPush{ctx.eye_base, shutter_, moved_ ? 1u : 0u, history_weight_,
                                     {ctx.render.width, ctx.render.height}});
}

}  // namespace parallax
