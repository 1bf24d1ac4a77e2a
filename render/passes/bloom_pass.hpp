#pragma once
// Bloom (section 4.2 of the algorithms digest; docs/rendering.md, "Bloom"): three passes
// at ¼ of the render size per axis (1/16 of the render pixels), each eye in its own layer.
//   bloom_bright  hdr_color (+ exposure) -> bloom_bright : the energy above the threshold
//   bloom_blur_x  bloom_bright -> bloom_blur_x           : 1-D Gaussian along x
//   bloom_blur_y  bloom_blur_x -> glare                  : 1-D Gaussian along y, × strength
// The composite adds `glare` (bloom, then the lens flare on top) before tone mapping.
// See shaders/bloom_bright.frag and shaders/bloom_blur.frag.
#include <optional>

#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

constexpr uint32_t kBloomDivisor = 4;  // shaders/bloom.glsl
constexpr VkFormat kGlareFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
// What the composite adds to the HDR image: bloom and flare, ¼ size, both eyes.
constexpr const char* kGlareImage = "glare";

GraphImageDesc glare_image_desc();

class BloomBrightPass final : public FullscreenPass {
public:
    // `exposure_standin`: bound when there is no tone mapping (then the absolute luminance
    // is thresholded and the exposure is never read).
    BloomBrightPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, const BloomEffect& bloom,
                    const std::optional<TonemapEffect>& tonemap, VkImageView exposure_standin);

    std::string name() const override { return "bloom_bright"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    BloomEffect bloom_;
    std::optional<TonemapEffect> tonemap_;
};

class BloomBlurPass final : public FullscreenPass {
public:
    enum class Axis : uint32_t { X = 0, Y = 1 };
    // Along x: bloom_bright -> bloom_blur_x; along y: bloom_blur_x -> glare (× strength).
    BloomBlurPass(vk::VulkanContext& ctx, const FrameResources& frame, const BloomEffect& bloom, Axis axis);

    std::string name() const override { return axis_ == Axis::X ? "bloom_blur_x" : "bloom_blur_y"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    BloomEffect bloom_;
    Axis axis_;
};

}  // namespace parallax
