#pragma once
// The sample counts of a scene's screen effects, as the budget governor turns them
// (runtime/effect_knobs.hpp): bloom's blur taps, depth of field's gather samples, motion
// blur's samples along the trail, the light shafts' march samples, ambient obscurance's
// samples per pixel block (N). Each is a
// specialisation constant of its pass, so a change rebuilds that pass and recompiles the
// graph between frames (StereoRenderer::set_effect_samples). 0: the scene has no such effect
// (what runs), or leave it as it is (a change).
namespace parallax {

struct EffectSamples {
    int bloom_taps = 0;
    int dof_samples = 0;
    int motion_blur_samples = 0;
    int shafts_samples = 0;
    int ao_samples = 0;

    bool operator==(const EffectSamples&) const = default;
};

}  // namespace parallax
