#pragma once
// The last pass: the panel image of each eye from its display-encoded render — rotational
// timewarp to the newest pose, lens distortion and chromatic-aberration pre-compensation
// (or a plain resample when distortion is off), into the panel's sRGB image.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr VkFormat kPanelFormat = VK_FORMAT_R8G8B8A8_UNORM;

class DistortionPass final : public FullscreenPass {
public:
    DistortionPass(vk::VulkanContext& ctx, const FrameResources& frame, bool distort);

    std::string name() const override { return distort_ ? "distortion" : "panel_resample"; }
    PassIO declare() const override;

private:
    bool distort_;
};

}  // namespace parallax
