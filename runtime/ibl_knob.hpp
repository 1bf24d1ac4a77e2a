#pragma once
// The governor's environment-lighting knob (issue 12): level 0 the split-sum image-based
// lighting, 1 the BRDF table's fetch replaced by Karis' analytic fit, 2 also the
// pre-filtered map's trilinear fetch by the irradiance map at the reflected direction
// (shaders/brdf.glsl, IBL_LEVEL). Registered only when the scene has an environment and a
// GGX material to light. Each level drops a fetch per shaded pixel of those materials (on
// lavapipe ≈ 3 ns per RGBA16F fetch-pixel, docs/performance.md); the error is the glossy
// reflections' (level 2 blurs every reflection to the roughest lobe), measured by
// `replay --measure-curves`. A change rebuilds the forward pipelines and recompiles between
// frames (StereoRenderer::set_ibl_level).
#include <algorithm>
#include <string>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class IblKnob final : public QualityKnob {
public:
    explicit IblKnob(StereoRenderer& renderer) : renderer_(renderer), start_(renderer.ibl_level()) {}
    std::string name() const override { return "ibl_level"; }
    // From the level the renderer starts at down to the cheapest; 1 without environment lighting.
    int level_count() const override { return std::max(1, renderer_.ibl_level_count() - start_); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        if (renderer_.ibl_level_count() > 1) renderer_.set_ibl_level(start_ + level);
    }
    // A start value until measured: the environment fetches are 2–4 of forward's 8–12.
    double cost_factor_per_level() const override { return 0.95; }

private:
    StereoRenderer& renderer_;
    int start_;
    int level_ = 0;
};

}  // namespace parallax
