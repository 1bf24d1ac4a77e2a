// The governor's effect knobs (runtime/effect_knobs.hpp) on real frames (lavapipe,
// validation on): each effect's sample count halves per level from the scene's own; a level
// takes effect at the next frame (a recompile), and that frame is the one a renderer built
// with the scene asking for that count draws, bit for bit — in both stereo modes — and not
// the start's. Scenes from replays/scenes/ at 64² per eye.
#include <gtest/gtest.h>

#include <functional>
#include <stdexcept>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include "runtime/effect_knobs.hpp"
#include "tests/render/knob_testing.hpp"

namespace parallax {
namespace {

using testing::eye_height_pose;
using testing::scene_file;
using testing::VulkanTest;
using Effect = EffectSamplesKnob::Effect;

HmdProfile small() { return testing::knob_hmd(64); }

// Two frames a refresh apart with the head turning (motion blur's head motion off by
// default: the dof_motion scene blurs nothing then, and the test says so by its count check).
StereoImages two_frames(StereoRenderer& renderer, const glm::dquat& look = glm::dquat(1, 0, 0, 0)) {
    renderer.render(eye_height_pose(look), 1'000'000'000);
    renderer.render(eye_height_pose(look * glm::angleAxis(0.02, glm::dvec3(0, 1, 0))), 1'011'111'111);
    return renderer.read_back();
}

struct Case {
    const char* scene;
    Effect effect;
    std::function<void(Effects&, int)> set;  // the scene asking for `n` samples
    bool changes_pixels;  // whether fewer samples change this scene's frame at all
    glm::dquat look = glm::dquat(1, 0, 0, 0);
};

// Bloom needs something above its threshold in view: the sun of bloom_flare.json, behind
// the default view and 48° up.
const glm::dquat kTowardTheSun = glm::angleAxis(glm::pi<double>(), glm::dvec3(0, 1, 0)) *
                                 glm::angleAxis(glm::radians(45.0), glm::dvec3(1, 0, 0));

class EffectKnobsTest : public VulkanTest {};

TEST_F(EffectKnobsTest, EachLevelRendersAsASceneAskingForItsCount) {
    const Case cases[] = {
        {"bloom_flare.json", Effect::Bloom, [](Effects& e, int n) { e.bloom->taps = n; }, true, kTowardTheSun},
        {"dof_motion.json", Effect::Dof, [](Effects& e, int n) { e.dof->samples = n; }, true},
        {"dof_motion.json", Effect::MotionBlur, [](Effects& e, int n) { e.motion_blur->samples = n; }, false},
        {"shafts.json", Effect::Shafts, [](Effects& e, int n) { e.shafts->samples = n; }, true},
        {"ao.json", Effect::Ao, [](Effects& e, int n) { e.ao->samples = n; }, true},
    };
    for (const Case& c : cases) {
        Scene scene = scene_file(c.scene);
        // At 64² the default 0.8° bloom is under a texel of its ¼-size image: every tap
        // count gives the same glow. 10° spreads it over several.
        if (c.effect == Effect::Bloom) scene.effects.bloom->sigma_deg = 10.0f;
        // ao.json's N = 16 in 4×4 blocks is one point per pixel already: nothing to lower.
        if (c.effect == Effect::Ao) scene.effects.ao->samples = 64;
        for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
            RendererOptions options;
            options.stereo = mode;
            StereoRenderer renderer(ctx(), small(), scene, options);
            EffectSamplesKnob knob(renderer, c.effect);
            SCOPED_TRACE(knob.name() + " " + to_string(mode));
            ASSERT_GE(knob.level_count(), 2);
            const StereoImages start = two_frames(renderer, c.look);
            const int last = knob.level_count() - 1;
            knob.set_level(last);
            const StereoImages lowered = two_frames(renderer, c.look);
            Scene asking = scene;
            c.set(asking.effects, knob.samples(last));
            StereoRenderer built(ctx(), small(), asking, options);
            const StereoImages expected = two_frames(built, c.look);
            knob.set_level(0);
            const StereoImages raised = two_frames(renderer, c.look);
            const std::vector<int> eyes = testing::eyes_to_check(ctx(), mode);
            testing::expect_rendered_as_built(eyes, start, lowered, expected, c.changes_pixels);
            testing::expect_back_at_start(eyes, start, raised);
        }
    }
}

TEST_F(EffectKnobsTest, LevelsHalveFromTheScenesCountAndAbsentEffectsHaveNone) {
    const Scene scene = scene_file("dof_motion.json");  // dof 16 samples, motion blur 8
    StereoRenderer renderer(ctx(), small(), scene, RendererOptions{});
    EffectSamplesKnob dof(renderer, Effect::Dof), blur(renderer, Effect::MotionBlur), bloom(renderer, Effect::Bloom);
    ASSERT_EQ(dof.level_count(), 4);
    EXPECT_EQ(dof.samples(0), 16);
    EXPECT_EQ(dof.samples(3), 2);
    EXPECT_EQ(blur.level_count(), 3);  // 8, 4, 2
    EXPECT_EQ(bloom.level_count(), 1) << "no bloom: nothing to lower";
    EffectSamples change;
    change.bloom_taps = 5;
    EXPECT_THROW(renderer.set_effect_samples(change), std::logic_error);
    EffectSamplesKnob ao(renderer, Effect::Ao);
    EXPECT_EQ(ao.level_count(), 1) << "no obscurance: nothing to lower";

    // With M×M blocks a pixel takes max(N / M², 1) samples: below N = M² nothing is saved.
    Scene ao_scene = scene_file("ao.json");  // N = 16, M = 4
    {
        StereoRenderer one_per_pixel(ctx(), small(), ao_scene, RendererOptions{});
        EXPECT_EQ(EffectSamplesKnob(one_per_pixel, Effect::Ao).level_count(), 1) << "N = M²: nothing to lower";
    }
    ao_scene.effects.ao->samples = 64;
    StereoRenderer with_ao(ctx(), small(), ao_scene, RendererOptions{});
    EffectSamplesKnob obscurance(with_ao, Effect::Ao);
    ASSERT_EQ(obscurance.level_count(), 3);  // 64, 32, 16
    EXPECT_EQ(obscurance.samples(2), 16);
    ao_scene.effects.ao->block = 1;  // no interleaving: down to 4 points per pixel
    StereoRenderer per_pixel(ctx(), small(), ao_scene, RendererOptions{});
    EffectSamplesKnob plain(per_pixel, Effect::Ao);
    ASSERT_EQ(plain.level_count(), 5);  // 64, 32, 16, 8, 4
    EXPECT_EQ(plain.samples(4), 4);
}

}  // namespace
}  // namespace parallax
