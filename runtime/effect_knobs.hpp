#pragma once
// The governor's effect knobs (issues 10 and 12): the sample counts of the scene's bloom
// blur, depth of field, motion blur, light shafts and ambient obscurance, each halved per level from the
// scene's own count down to the fewest that still make the effect and still save work
// (StereoRenderer::fewest_effect_samples: bloom's 3 taps, 2 gather or trail samples,
// shafts' 8 march samples and AO's 4 points, but for the interleaved effects never under M²,
// where every pixel of an M×M block already takes one sample).
// Registered only for the effects the scene has. A change rebuilds the pass and
// recompiles the graph between frames (StereoRenderer::set_effect_samples): one hitch
// frame, which the governor leaves out of its estimate. The cost factor is a start; the
// governor measures each step's ratio as it runs (docs/frame-loop.md). The tradeoff
// figures (docs/performance.md, docs/rendering.md) put each effect's passes at 0.06–0.4×
// forward, so halving their samples saves a few percent to a fifth of a frame.
#include <algorithm>
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class EffectSamplesKnob final : public QualityKnob {
public:
    enum class Effect { Bloom, Dof, MotionBlur, Shafts, Ao };

    EffectSamplesKnob(StereoRenderer& renderer, Effect effect) : renderer_(renderer), effect_(effect) {
        const int start = renderer.effect_samples().*member();
        for (int n = start; n >= fewest() && start > 0; n /= 2) {
            // Bloom's blur is symmetric about its centre tap: keep the count odd.
            const int count = effect_ == Effect::Bloom ? std::max(fewest(), n | 1) : n;
            if (counts_.empty() || count < counts_.back()) counts_.push_back(count);
        }
    }
    std::string name() const override {
        switch (effect_) {
            case Effect::Bloom: return "bloom_taps";
            case Effect::Dof: return "dof_samples";
            case Effect::MotionBlur: return "motion_blur_samples";
            case Effect::Shafts: return "shafts_samples";
            case Effect::Ao: break;
        }
        return "ao_samples";
    }
    // 1 when the scene has no such effect (nothing to lower: not registered).
    int level_count() const override { return std::max(1, int(counts_.size())); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        if (counts_.empty()) return;
        EffectSamples change;  // every other field 0: left as it is
        change.*member() = counts_[size_t(level)];
        renderer_.set_effect_samples(change);
    }
    double cost_factor_per_level() const override { return 0.92; }
    int samples(int level) const { return counts_[size_t(level)]; }

private:
    int fewest() const { return renderer_.fewest_effect_samples().*member(); }
    int EffectSamples::*member() const {
        switch (effect_) {
            case Effect::Bloom: return &EffectSamples::bloom_taps;
            case Effect::Dof: return &EffectSamples::dof_samples;
            case Effect::MotionBlur: return &EffectSamples::motion_blur_samples;
            case Effect::Shafts: return &EffectSamples::shafts_samples;
            case Effect::Ao: break;
        }
        return &EffectSamples::ao_samples;
    }

    StereoRenderer& renderer_;
    Effect effect_;
    std::vector<int> counts_;  // dearest first
    int level_ = 0;
};

}  // namespace parallax
