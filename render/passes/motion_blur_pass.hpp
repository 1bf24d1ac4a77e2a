#pragma once
// Motion blur (section 4.4 of the algorithms digest; docs/rendering.md, "Depth of field
// and motion blur"): one half-size pass (¼ of the pixels) per eye after depth of field,
// merged into the full-size image by the composite (shaders/camera_blur.glsl).
//   motion_blur  colour (hdr_color, or DoF's half-size hdr_dof) + depth + object_velocity
//                -> hdr_motion (½ × ½; alpha: the blur radius in render pixels)
// Per pixel, the motion over the frame: a moving instance's (velocity pass) where it is
// the surface the eye sees, else — with head motion only — the static world's, from the
// depth and the previous frame's view-projection. The pixel is averaged along that motion
// over the part of the frame interval the shutter is open (exposure_s / Δt, at most 1), so
// the trail is velocity × exposure at any frame rate. An exposure longer than the interval
// also averages recent frames: with `accumulate` the pass mixes in the previous frame's
// output (motion_history_pass.hpp) at history_weight(). See shaders/motion_blur.frag.
#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

constexpr const char* kMotionBlurImage = "hdr_motion";

// The share of this frame's motion the shutter sees: exposure / Δt, at most 1; 0 when no
// time passed (Δt = 0, the first frame, a time jump): such a frame is not blurred.
float shutter_fraction(double exposure_s, double dt_s);

class MotionBlurPass final : public FullscreenPass {
public:
    // `input_is_half`: the input is depth of field's half-size image, not the render-size one.
    // `accumulate`: a MotionHistoryPass keeps the output for the next frame (accumulates()).
    MotionBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                   const MotionBlurEffect& blur, bool input_is_half, bool accumulate);

    std::string name() const override { return "motion_blur"; }
    PassIO declare() const override;
    // Δt of this frame (0: a first frame).
    void set_frame_interval(double dt_s);
    // Whether any instance moved since the previous frame: without one and without head
    // motion nothing can blur, and the pass reads only the colour.
    void set_moved(bool moved) { moved_ = moved; }

private:
    MotionBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                   const MotionBlurEffect& blur, bool input_is_half, bool accumulate, vk::Image history_standin);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    vk::Image history_standin_;  // bound for motion_history without a long exposure
    MotionBlurEffect blur_;
    bool accumulate_ = false;
    float shutter_ = 0.0f;
    float history_weight_ = 0.0f;
    bool moved_ = false;
};

}  // namespace parallax
