#pragma once
// The interleaved-sampling block sum (sections 4.5 and 4.6 of the algorithms digest;
// docs/rendering.md, "Light shafts"): one axis of the separable M×M sum of (value, weight)
// texels, depth-aware so it does not sum across silhouettes (shaders/block_sum.frag).
// Two of them (X then Y) turn each texel's N/M² subset into the full N-sample estimate,
// Σ value / Σ weight. For any interleaved screen effect: light shafts, ambient obscurance.
#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

// Two texels' representative pixels see the same surface when their view depths are
// within this fraction of the larger (shaders/shafts.glsl same_surface): 10 % — the
// in-scattering grows about linearly with distance, so a neighbour 10 % nearer or farther
// is at most ~10 % off, while a silhouette's jump is usually far more.
constexpr float kBlockSumSameSurface = 0.1f;

// The interleaved effects' (shafts, AO) sampling pattern as their shaders' specialisation
// constant: 0 interleaved, 1 independent, 2 identical (shaders/shafts.glsl).
constexpr uint32_t pattern_constant(ShaftsPattern pattern) {
    switch (pattern) {
        case ShaftsPattern::Interleaved: return 0;
        case ShaftsPattern::Independent: return 1;
        case ShaftsPattern::Identical: break;
    }
    return 2;
}

// What the texels hold, which picks the shaders.
enum class BlockSumTexels {
    // (value · weight, weight[, more channels summed alike]), the silhouettes found in
    // `depth` (ambient obscurance; shaders/block_sum.frag on both axes).
    ValueWeight,
    // Packed (estimate, representative view depth) texels of weight 1 (shaders/shafts.glsl
    // pack_estimate: the light shafts', ambient obscurance's below full size), the
    // silhouettes found by the depths they carry: X reads them and writes (Σ, weight, depth)
    // as kPackedSumFormat, Y writes the estimate packed again (shaders/packed_sum_x.frag,
    // shaders/packed_sum_y.frag). `depth` is neither read nor bound.
    Packed,
    // The same texels in; Y writes (estimate, weight 1) as two floats, for a reader at full
    // size that needs no depth (ambient obscurance's forward pass;
    // shaders/packed_sum_y_value_weight.frag).
    PackedToValueWeight,
};

// Between a packed block sum's two axes: (Σ estimate, Σ weight, the centre's view depth, 0).
constexpr VkFormat kPackedSumFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

struct BlockSumConfig {
    std::string input, output;
    int block = 4;    // M
    int divisor = 1;  // the images are 1/divisor of the render size per axis
    float far_m = 100.0f;  // depths beyond (and the sky) count as this far
    VkFormat format = VK_FORMAT_R16G16_SFLOAT;  // the output's: (value, weight)
    std::string depth = "depth";  // the render-size depth the silhouettes are found in (ValueWeight only)
    BlockSumTexels texels = BlockSumTexels::ValueWeight;
};

class BlockSumPass final : public FullscreenPass {
public:
    enum class Axis { X, Y };
    BlockSumPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string name, const BlockSumConfig& config,
                 Axis axis);

    std::string name() const override { return name_; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    std::string name_;
    BlockSumConfig config_;
};

}  // namespace parallax
