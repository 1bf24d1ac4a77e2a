#pragma once
// Ambient obscurance (section 4.6 of the algorithms digest; docs/rendering.md, "Ambient
// obscurance"), on both eyes, before the forward pass, only with effects.ao in the scene:
//   ao_depth      the depth prepass (ao_depth_pass.hpp) -> ao_depth
//   ao            ao_depth -> the accessibility A (the digest's O(s); 1 − A is the
//                 obscurance), containment test or ray march, each texel at its pattern's
//                 samples, at 1/D size (shaders/ao.frag)
//   ao_sum_x, ao_sum_y (block_sum_pass.hpp; interleaved with M > 1 only): the depth-aware
//                 M×M block sum (below full size on packed texels, kAoPackedFormat)
//   ao_upsample   (D > 1 only) depth-aware to the render size (shaders/ao_upsample.frag)
// The last of them writes kAoImage, (A, weight) at the render size, which forward.frag
// multiplies into the ambient (image-based) term only, with the scene's indirect light.
// With indirect "bleeding" (scale 1 only) the ao pass (shaders/ao_bleeding.frag) also
// writes the occluders' previous-frame colour, block-summed alike by ao_bleed_sum_x/_y
// into kAoBleedingImage, and ao_history (shaders/ao_history.frag), after forward, keeps
// this frame's colour and depth for the next frame.
#include <array>

#include <glm/glm.hpp>

#include "render/passes/fullscreen_pass.hpp"
#include "render/vk/buffer.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

constexpr const char* kAoSamplesImage = "ao_samples";   // the ao pass's, when the block sum follows
constexpr const char* kAoEstimateImage = "ao_estimate"; // at 1/D, when the upsample follows
constexpr const char* kAoImage = "ao_accessibility";    // (A, weight) at the render size: forward reads it
constexpr VkFormat kAoFormat = VK_FORMAT_R16G16_SFLOAT;
// ao_samples when ao_packed_texels, and ao_estimate below full size: (A, representative view
// depth) packed as two half floats in one texel (shaders/shafts.glsl pack_estimate, as the
// light shafts' texels), block-summed as BlockSumTexels::Packed, so the upsample reads four
// texels by one gather (at full size the block sum writes kAoImage as (A, 1):
// BlockSumTexels::PackedToValueWeight).
constexpr VkFormat kAoPackedFormat = VK_FORMAT_R32_UINT;
constexpr const char* kAoBleedSamplesImage = "ao_bleed_samples";  // the ao pass's, when the block sum follows
constexpr const char* kAoBleedingImage = "ao_bleeding";  // (Σ L, disoccluded) per sample: forward reads it
constexpr const char* kAoHistoryImage = "ao_history";    // the previous frame's (rgb, view depth)
constexpr VkFormat kAoBleedingFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
// Depths beyond (and the sky, reverse-Z 0) count as this far: past the 10 km the scenes reach.
constexpr float kAoFarM = 1e5f;
// A point counts as behind the depth buffer when it is more than max(kAoBiasRadius·R,
// kAoBiasDepth·depth) behind: the reconstructed normal's and the depth's own error on a
// flat surface (a 24-bit-like relative error of reverse-Z float is far below this).
constexpr float kAoBiasRadius = 0.02f;
constexpr float kAoBiasDepth = 2e-4f;

// Whether the ao pass's output needs the block sum: interleaved with M > 1.
bool ao_block_sum(const AoEffect& ao);
// Whether the ao pass writes packed (A, representative view depth) texels (kAoPackedFormat):
// below full size, and at full size when the block sum follows without colour bleeding
// (whose sums divide by the (A, weight) image's weight). The block sum then finds the
// silhouettes in the depths the texels carry, 4 fetches a pixel and axis, not 4 + 5.
bool ao_packed_texels(const AoEffect& ao);
// The image the ao pass writes: samples for the block sum, the 1/D estimate, or kAoImage.
std::string ao_pass_output(const AoEffect& ao);
// The image the block sum's Y pass writes (when there is one).
std::string ao_sum_output(const AoEffect& ao);

class AoPass final : public FullscreenPass {
public:
    AoPass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao);

    std::string name() const override { return "ao"; }
    PassIO declare() const override;

private:
    AoPass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao, vk::Buffer kernel);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    AoEffect ao_;
    vk::Buffer kernel_;  // ao_kernel.hpp: the sample points, binding 3
};

// The forward colour and its view depth into the history image the next frame's
// bleeding reads.
class AoHistoryPass final : public FullscreenPass {
public:
    AoHistoryPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string color);

    std::string name() const override { return "ao_history"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
};

class AoUpsamplePass final : public FullscreenPass {
public:
    AoUpsamplePass(vk::VulkanContext& ctx, const FrameResources& frame, const AoEffect& ao);

    std::string name() const override { return "ao_upsample"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    AoEffect ao_;
};

// A foveated frame's inset (docs/rendering.md, "Foveated rendering", "Effects on the
// inset"): the periphery's accessibility, computed once for the whole field, resampled
// bilinearly at each inset pixel's field position into the inset-sized image the inset's
// forward pass reads (ForwardPass::read_obscurance's image). Before the inset's forward
// pass, so without the inset's depth: plain bilinear over the (A·w, w) pairs.
//   ao_inset  ao_accessibility -> ao_accessibility_inset (the inset's size)
constexpr const char* kAoInsetImage = "ao_accessibility_inset";
// With indirect "bleeding" also ao_bleeding -> ao_bleeding_inset (the same weights): the
// occluders' colour is the periphery's (its history is the periphery's forward colour,
// a frame old, which the bleeding reads at ¼ of the obscurance's detail anyway).
constexpr const char* kAoBleedingInsetImage = "ao_bleeding_inset";

class AoInsetPass final : public FullscreenPass {
public:
    AoInsetPass(vk::VulkanContext& ctx, const FrameResources& frame, VkExtent2D extent,
                const std::array<glm::vec4, 2>& field_from_inset, bool bleeding = false);

    std::string name() const override { return "ao_inset"; }
    PassIO declare() const override;
    // The inset's new size and place, from the next compile.
    void set_inset(VkExtent2D extent, const std::array<glm::vec4, 2>& field_from_inset);

private:
    AoInsetPass(vk::VulkanContext& ctx, const FrameResources& frame, VkExtent2D extent,
                const std::array<glm::vec4, 2>& field_from_inset, bool bleeding, vk::Image standin);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    vk::Image bleeding_standin_;  // bound without colour bleeding (never read then)
    VkExtent2D extent_;
    std::array<glm::vec4, 2> field_from_inset_;  // uv_field = uv_inset · xy + zw, per eye
    bool bleeding_;
};

}  // namespace parallax
