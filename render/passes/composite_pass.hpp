#pragma once
// The HDR chain's one full-resolution pass (docs/rendering.md, "HDR chain"): tone mapping
// with the adapted luminance when the scene asks for it, then the display encoding into
// the 8-bit sRGB eye images the panel pass resamples. Without tone mapping it is the
// clamp-and-encode of the HDR values. See shaders/composite.frag.
#include <optional>

#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

constexpr VkFormat kDisplayColorFormat = VK_FORMAT_R8G8B8A8_UNORM;

class CompositePass final : public FullscreenPass {
public:
    // `output_format`: the display image's; tests read the encoded values in float.
    CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                  const std::optional<TonemapEffect>& tonemap, VkFormat output_format = kDisplayColorFormat);

    std::string name() const override { return "composite"; }
    PassIO declare() const override;

private:
    CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                  const std::optional<TonemapEffect>& tonemap, VkFormat output_format, vk::Image standin);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;

    vk::Image exposure_standin_;  // bound when there is no tone mapping (never read then)
    std::optional<TonemapEffect> tonemap_;
    VkFormat output_format_;
};

}  // namespace parallax
