#pragma once
// The FXAA-class post filter (scene antialiasing.post = "fxaa"; shaders/fxaa.frag): the
// cheap alternative to MSAA. Reads the display-encoded eye images (`display_color`) and
// writes `display_fxaa`, which the panel pass then reads; per eye, never across eyes.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr const char* kFxaaImage = "display_fxaa";

class FxaaPass final : public FullscreenPass {
public:
    FxaaPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input);

    std::string name() const override { return "fxaa"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
};

}  // namespace parallax
