#pragma once
// The per-pixel panel pass (`--distortion per-pixel`, the reference for the lens mesh,
// lens_mesh_pass.hpp): the panel image of each eye from its display-encoded render — rotational
// timewarp to the newest pose, lens distortion and chromatic-aberration pre-compensation
// (or a plain resample when distortion is off), into the panel's sRGB image.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr VkFormat kPanelFormat = VK_FORMAT_R8G8B8A8_UNORM;

// What a panel pass declares (this one and the lens mesh, lens_mesh_pass.hpp): reads
// `input`, clears and writes `panel` at panel size, in the late (composite) phase.
PassIO panel_pass_io(const std::string& input);

class DistortionPass final : public FullscreenPass {
public:
    // `input`: the display-encoded eye images (display_color, or the post filter's output).
    DistortionPass(vk::VulkanContext& ctx, const FrameResources& frame, bool distort, std::string input = "display_color");

    std::string name() const override { return distort_ ? "distortion" : "panel_resample"; }
    PassIO declare() const override;

private:
    bool distort_;
};

}  // namespace parallax
