#pragma once
// The governor's shadow knob (issue 12): the directional light's cascade resolution,
// halved per level from the scene's own down to 512 texels per side (below that the
// shadow edges of a 2 m cascade step by more than a few centimetres). Registered only when
// the scene has cascaded shadows. A change rebuilds the shadow pass and recompiles between
// frames (StereoRenderer::set_shadow_resolution). The shadow pass renders the casters
// once per cascade into the map, so its cost falls with the texels; the forward pass's
// filtering does not change (the same PCF taps per pixel), so the saving is the shadow
// pass's share of the frame, measured by `replay --measure-curves`.
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class ShadowResolutionKnob final : public QualityKnob {
public:
    static constexpr uint32_t kFewestTexels = 512;

    explicit ShadowResolutionKnob(StereoRenderer& renderer) : renderer_(renderer) {
        for (uint32_t n = renderer.shadow_resolution(); n >= kFewestTexels; n /= 2) texels_.push_back(n);
    }
    std::string name() const override { return "shadow_resolution"; }
    // 1 when the scene has no cascaded shadows, or its maps are already at the fewest.
    int level_count() const override { return std::max(1, int(texels_.size())); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        if (!texels_.empty()) renderer_.set_shadow_resolution(texels_[size_t(level)]);
    }
    // A start value until measured: the shadow pass is a tenth to a third of a shadowed
    // frame here (docs/performance.md, "Shadow cascades"), and a halving takes 3/4 of it.
    double cost_factor_per_level() const override { return 0.9; }
    uint32_t texels(int level) const { return texels_[size_t(level)]; }

private:
    StereoRenderer& renderer_;
    std::vector<uint32_t> texels_;  // dearest first
    int level_ = 0;
};

}  // namespace parallax
