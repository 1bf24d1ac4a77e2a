#pragma once
// The luminance meter's first step (section 4.1): the HDR image that enters tone mapping
// -> Σ w·log(δ + Y), Σ w per 4×4 block, at ¼ of the render size per axis (1/16 of the
// pixels), both eyes. See shaders/luminance.frag; the exposure pass reduces it.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr uint32_t kLuminanceDivisor = 4;
// Per ¼-size texel: Σ w·log(δ + Y) and Σ w of its block.
constexpr VkFormat kLogLuminanceFormat = VK_FORMAT_R32G32_SFLOAT;

class LuminancePass final : public FullscreenPass {
public:
    LuminancePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, float center_weight);

    std::string name() const override { return "luminance"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    float center_weight_;
};

}  // namespace parallax
