#include "render/passes/motion_history_pass.hpp"

#include "render/passes/dof_pass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/motion_blur_pass.hpp"
#include "shaders/motion_history.frag.spv.h"

namespace parallax {

bool accumulates(const MotionBlurEffect& blur, double refresh_hz) {
    return refresh_hz > 0.0 && double(blur.exposure_s) * refresh_hz > 1.0;
}

float history_weight(double exposure_s, double dt_s) {
    if (!(dt_s > 0.0) || !(exposure_s > dt_s)) return 0.0f;
    return float((exposure_s - dt_s) / (exposure_s + dt_s));
}

MotionHistoryPass::MotionHistoryPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string source,
                                     bool source_is_half)
    : FullscreenPass(ctx, frame, motion_history_frag_spv,
                     FullscreenConfig{{FullscreenInput{kMotionBlurImage, VK_NULL_HANDLE, true},
                                       FullscreenInput{source, VK_NULL_HANDLE, true}},
                                      4 * sizeof(uint32_t),
                                      {source_is_half ? 1u : 0u},
                                      {}}),
      source_(std::move(source)) {}

PassIO MotionHistoryPass::declare() const {
    PassIO io;
    io.sampled = {kMotionBlurImage, source_};
    GraphImageDesc desc{kHdrColorFormat, SizeClass::Render, 2};
    desc.divisor = kCameraBlurDivisor;
    desc.history = true;
    io.color.push_back({kMotionHistoryImage, desc, std::nullopt});
    return io;
}

std::vector<uint8_t> MotionHistoryPass::push_constants(const PassContext& ctx) const {
    struct {
        uint32_t eye_base;
        uint32_t pad;
        uint32_t render_extent[2];
    } push{ctx.eye_base, 0, {ctx.render.width, ctx.render.height}};  // mirrors `Params` in shaders/motion_history.frag
    return push_bytes(push);
}

}  // namespace parallax
