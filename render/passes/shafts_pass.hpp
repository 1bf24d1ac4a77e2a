#pragma once
// Light shafts (section 4.5 of the algorithms digest; docs/rendering.md, "Light shafts"):
// single scattering of the sun in the scene's homogeneous medium, on both eyes, added to
// the HDR image before anything of the chain reads it. Only with a "medium" in the scene.
//   shafts        depth + shadow_map -> shafts_march (1/D size, packed): the march's lit
//                 transmittance Σ V ∫ e^{−σ_t l} dl, each texel at its pattern's offsets
//                 (shaders/shafts.frag)
//   shafts_sum_x, shafts_sum_y (block_sum_pass.hpp, BlockSumTexels::Packed; interleaved
//                 with M > 1 only): the depth-aware M×M block sum -> shafts_light (packed)
//   shafts_apply  depth + shafts_light -> hdr_color, drawn onto it (render size):
//                 e^{−σ_t s}·L + σ_s·E·p(θ)·T_lit by the blend, T_lit upsampled depth-aware
//                 (shaders/shafts_apply.frag)
// The cascades are the forward pass's (one set for both eyes), so the eyes agree on
// which parts of the medium are lit.
#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"
#include "render/scene/medium.hpp"
#include "render/scene/scene.hpp"
#include "render/vk/image.hpp"

namespace parallax {

constexpr const char* kShaftsMarchImage = "shafts_march";
constexpr const char* kShaftsLightImage = "shafts_light";  // after the block sum
// The march's image and the block sum's result: the lit transmittance in metres (weight 1)
// and the representative pixel's view depth, two half floats packed in one 32-bit texel
// (shaders/shafts.glsl pack_estimate), so the render-size merge reads four texels' both by
// one gather of 4 bytes a texel.
constexpr VkFormat kShaftsLightFormat = VK_FORMAT_R32_UINT;

// The light that scatters: the shadowed directional light (the cascades' light), else
// the first directional light; nullopt: nothing scatters (the medium only extinguishes).
std::optional<size_t> shafts_sun(const Scene& scene);
// Whether the march's output needs the block sum: interleaved with M > 1.
bool shafts_block_sum(const ShaftsEffect& shafts);

class ShaftsPass final : public FullscreenPass {
public:
    // `output`: kShaftsLightImage when no block sum follows, else kShaftsMarchImage.
    ShaftsPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene, const Medium& medium,
               const ShaftsEffect& shafts, std::string output);

    std::string name() const override { return "shafts"; }
    PassIO declare() const override;

private:
    ShaftsPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene, const Medium& medium,
               const ShaftsEffect& shafts, std::string output, vk::Image standin);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    vk::Image shadow_standin_;  // bound without cascades (never read: the count is 0)
    Medium medium_;
    ShaftsEffect shafts_;
    bool cascades_;
    std::string output_;
};

// A foveated frame's inset (docs/rendering.md, "Foveated rendering", "Effects on the
// inset"): its own colour and depth, at its fixed size, with the periphery's lit
// transmittance read where its pixels lie in the field (the inverse of its uv map).
struct ShaftsApplyInset {
    std::string pass = "shafts_apply_inset";
    std::string depth;  // the inset's own
    VkExtent2D extent{};
    std::array<glm::vec4, 2> field_from_inset{};  // uv_field = uv_inset · xy + zw, per eye
};

class ShaftsApplyPass final : public FullscreenPass {
public:
    // `target`: the HDR image the shafts are drawn onto (the forward pass's, or the inset's).
    ShaftsApplyPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene, std::string target,
                    const Medium& medium, const ShaftsEffect& shafts, std::optional<ShaftsApplyInset> inset = {});

    std::string name() const override { return inset_ ? inset_->pass : "shafts_apply"; }
    PassIO declare() const override;
    // The inset's new size and place (the inset pass only), from the next compile.
    void set_inset(VkExtent2D extent, const std::array<glm::vec4, 2>& field_from_inset);

private:
    void describe(vk::GraphicsPipelineDesc& desc) const override;
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    std::string target_;
    Medium medium_;
    ShaftsEffect shafts_;
    std::optional<size_t> sun_;
    std::optional<ShaftsApplyInset> inset_;
};

}  // namespace parallax
