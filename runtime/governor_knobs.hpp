#pragma once
// The governor's quality knobs of one renderer, built once per run from the renderer's
// current settings (each knob's level 0 is what the run starts at), in the governor's
// fixed order: cheapest error first after the resolution — the shading rate, the shadow
// maps' resolution, the environment lighting, the effects' samples (each only when the scene has the effect), the post filter (which does not
// lower shimmer anyway), MSAA last; on a foveated frame then the periphery before the
// inset, so the centre goes last. `parallax replay` hands them to the governor, and
// `replay --measure-curves` measures each one's curve level by level (runtime/curve_probe.hpp),
// so a curves file holds exactly the knobs and levels the governor will have.
#include <optional>
#include <vector>

#include "render/graph/render_graph.hpp"
#include "runtime/antialiasing_knobs.hpp"
#include "runtime/effect_knobs.hpp"
#include "runtime/foveation_knobs.hpp"
#include "runtime/ibl_knob.hpp"
#include "runtime/shading_rate_knob.hpp"
#include "runtime/shadow_knob.hpp"

namespace parallax {

struct GovernorKnobs {
    GovernorKnobs(StereoRenderer& renderer, const std::vector<uint32_t>& device_sample_counts)
        : shading_rate(renderer),
          shadow_resolution(renderer),
          ibl(renderer),
          shafts(renderer, EffectSamplesKnob::Effect::Shafts),
          ao(renderer, EffectSamplesKnob::Effect::Ao),
          dof(renderer, EffectSamplesKnob::Effect::Dof),
          motion_blur(renderer, EffectSamplesKnob::Effect::MotionBlur),
          bloom(renderer, EffectSamplesKnob::Effect::Bloom),
          post_filter(renderer, renderer.post_filter()),
          msaa(renderer, device_sample_counts, renderer.msaa_samples()) {
        if (renderer.foveation()) {
            periphery.emplace(renderer);
            inset.emplace(renderer);
        }
    }
    GovernorKnobs(const GovernorKnobs&) = delete;
    GovernorKnobs& operator=(const GovernorKnobs&) = delete;

    // The knobs with something to lower (more than one level), in the governor's order.
    std::vector<QualityKnob*> active() {
        std::vector<QualityKnob*> all{&shading_rate, &shadow_resolution, &ibl, &shafts, &ao, &dof, &motion_blur, &bloom, &post_filter, &msaa};
        if (periphery) all.push_back(&*periphery);
        if (inset) all.push_back(&*inset);
        std::vector<QualityKnob*> knobs;
        for (QualityKnob* knob : all)
            if (knob->level_count() > 1) knobs.push_back(knob);
        return knobs;
    }

    ShadingRateKnob shading_rate;
    ShadowResolutionKnob shadow_resolution;
    IblKnob ibl;
    EffectSamplesKnob shafts, ao, dof, motion_blur, bloom;
    PostFilterKnob post_filter;
    MsaaKnob msaa;
    std::optional<PeripheryScaleKnob> periphery;
    std::optional<InsetKnob> inset;
};

}  // namespace parallax
