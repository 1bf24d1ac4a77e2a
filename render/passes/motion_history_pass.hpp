#pragma once
// Motion blur's history for long exposures (section 4.4 of the algorithms digest, "average
// recent frames"; docs/rendering.md, "Depth of field and motion blur"): only when the
// scene's exposure can be longer than one refresh of the headset (accumulates()).
//   motion_history  hdr_motion + motion blur's input -> motion_history (½ × ½, history)
// It keeps this frame's half-size output for the next frame's motion_blur, and marks the
// texels that carry a trail (differ visibly from their own source colour), where the next
// frame keeps averaging even over the still world. See shaders/motion_history.frag.
#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

constexpr const char* kMotionHistoryImage = "motion_history";

// Whether a frame interval on a headset refreshing at `refresh_hz` (one refresh at the
// shortest) can be shorter than the exposure: only then frames are averaged.
bool accumulates(const MotionBlurEffect& blur, double refresh_hz);

// The previous frame's share in this one's output, h = (T − Δt)/(T + Δt) for an exposure T
// longer than the frame interval Δt, else 0 (and 0 when no time passed). Each frame's own
// blur covers its whole interval (mean age Δt/2), the recursion out = (1 − h)·blur +
// h·previous gives the mean age Δt/2 + Δt·h/(1 − h), and this h makes that T/2 — a box
// shutter's — at every frame rate; as Δt → 0 the weights become e^(−2a/T) for age a.
float history_weight(double exposure_s, double dt_s);

class MotionHistoryPass final : public FullscreenPass {
public:
    // `source`: motion blur's input; `source_is_half`: it is depth of field's half-size image.
    MotionHistoryPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string source, bool source_is_half);

    std::string name() const override { return "motion_history"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    std::string source_;
};

}  // namespace parallax
