#pragma once
// The FXAA-class post filter (scene antialiasing.post = "fxaa"; shaders/fxaa.frag): the
// cheap alternative to MSAA. Reads the display-encoded eye images (`display_color`) and
// writes `display_fxaa`, which the panel pass then reads; per eye, never across eyes.
#include <optional>

#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr const char* kFxaaImage = "display_fxaa";

// Where the filter writes: the eye images' `display_fxaa` (the default), or a foveated
// frame's inset (a second instance on `display_color_inset`, at the inset's fixed size).
struct FxaaTarget {
    std::string pass = "fxaa";
    std::string output = kFxaaImage;
    std::optional<VkExtent2D> fixed_extent = std::nullopt;  // nullopt: the render size
};

class FxaaPass final : public FullscreenPass {
public:
    FxaaPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, FxaaTarget target = {});

    std::string name() const override { return target_.pass; }
    PassIO declare() const override;
    // A fixed-size target's new size, from the next compile (a foveated frame's inset).
    void set_fixed_extent(VkExtent2D extent) { target_.fixed_extent = extent; }

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;

    FxaaTarget target_;
};

}  // namespace parallax
