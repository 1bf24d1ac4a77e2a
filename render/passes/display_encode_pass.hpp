#pragma once
// HDR eye images -> display-referred 8-bit sRGB eye images at render resolution (the
// display transform; tone mapping will take its place). See shaders/display_encode.frag.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr VkFormat kDisplayColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

class DisplayEncodePass final : public FullscreenPass {
public:
    DisplayEncodePass(vk::VulkanContext& ctx, const FrameResources& frame);

    std::string name() const override { return "display_encode"; }
    PassIO declare() const override;
};

}  // namespace parallax
