#pragma once
// The governor's anti-aliasing knobs (issue 14): the MSAA sample count and the post filter.
// Each registers only when the scene's start has something to lower (more than one sample,
// or FXAA on). A change recompiles the renderer's graph, so it costs one hitch frame (the
// governor ignores the frame after a change and holds a level for its hysteresis).
// Cost factors from `parallax tradeoff --knob antialiasing` (docs/rendering.md,
// "Anti-aliasing"): whole-frame GPU time measured in one run, the default scene, vive-90
// at scale 0.5, lavapipe. No errors per level yet: the tradeoff's errors are of display
// images at render resolution, the resolution's of the native panel, so they would not be
// commensurable in the planner (runtime/frame/pareto_ladder.hpp).
#include <algorithm>
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class MsaaKnob final : public QualityKnob {
public:
    // `counts`: the device's (supported_sample_counts); the levels are those up to `start`
    // (the count the run starts at), dearest first.
    MsaaKnob(StereoRenderer& renderer, const std::vector<uint32_t>& counts, uint32_t start) : renderer_(renderer) {
        for (uint32_t n : counts)
            if (n <= start) samples_.push_back(n);
        std::sort(samples_.rbegin(), samples_.rend());
    }
    std::string name() const override { return "msaa"; }
    int level_count() const override { return int(samples_.size()); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        renderer_.set_msaa(samples_[size_t(level)]);
    }
    // 4x -> 1x took the frame from 1.64 to 1.00 (0.61).
    double cost_factor_per_level() const override { return 0.61; }
    uint32_t samples(int level) const { return samples_[size_t(level)]; }

private:
    StereoRenderer& renderer_;
    std::vector<uint32_t> samples_;
    int level_ = 0;
};

class PostFilterKnob final : public QualityKnob {
public:
    // `start`: the filter the run starts with.
    PostFilterKnob(StereoRenderer& renderer, PostFilter start) : renderer_(renderer), start_(start) {}
    std::string name() const override { return "post_filter"; }
    // Level 1 turns the scene's filter off.
    int level_count() const override { return start_ == PostFilter::None ? 1 : 2; }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        renderer_.set_post_filter(level == 0 ? start_ : PostFilter::None);
    }
    // 1x + specular + FXAA -> 1x + specular took the frame from 1.30 to 0.95 (0.73).
    double cost_factor_per_level() const override { return 0.73; }

private:
    StereoRenderer& renderer_;
    PostFilter start_;
    int level_ = 0;
};

}  // namespace parallax
