// The governor's shadow knob (runtime/shadow_knob.hpp) on real frames (lavapipe, validation
// on): the cascades' resolution halves per level from the scene's own down to 512; a level
// takes effect at the next frame (the shadow pass rebuilt, the map re-allocated), and that
// frame is the one a renderer built with the scene asking for that resolution draws, bit for
// bit, in both stereo modes, and not the start's. replays/scenes/s4.json at 96² per eye.
#include <gtest/gtest.h>

#include <stdexcept>

#include <glm/gtc/quaternion.hpp>

#include "runtime/shadow_knob.hpp"
#include "tests/render/knob_testing.hpp"

namespace parallax {
namespace {

using testing::scene_file;
using testing::VulkanTest;

HmdProfile small() { return testing::knob_hmd(96); }

// Looking 35° down from 1.6 m onto the shadowed ground near the eye (the first cascade).
StereoImages frame(StereoRenderer& renderer) {
    return testing::eye_height_frame(renderer, glm::angleAxis(glm::radians(-35.0), glm::dvec3(1, 0, 0)));
}

class ShadowKnobTest : public VulkanTest {};

TEST_F(ShadowKnobTest, EachLevelRendersAsASceneAskingForItsResolution) {
    const Scene scene = scene_file("s4.json");  // 4 cascades of 2048²
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        RendererOptions options;
        options.stereo = mode;
        StereoRenderer renderer(ctx(), small(), scene, options);
        ShadowResolutionKnob knob(renderer);
        ASSERT_EQ(knob.level_count(), 3);
        EXPECT_EQ(knob.texels(0), 2048u);
        EXPECT_EQ(knob.texels(2), 512u);
        const StereoImages start = frame(renderer);
        knob.set_level(2);
        const StereoImages lowered = frame(renderer);
        EXPECT_EQ(renderer.shadow_resolution(), 512u);
        Scene asking = scene;
        asking.lights[0].shadow.resolution = 512;
        StereoRenderer built(ctx(), small(), asking, options);
        const StereoImages expected = frame(built);
        knob.set_level(0);
        const StereoImages raised = frame(renderer);
        const std::vector<int> eyes = testing::eyes_to_check(ctx(), mode);
        testing::expect_rendered_as_built(eyes, start, lowered, expected);
        testing::expect_back_at_start(eyes, start, raised);
    }
}

TEST_F(ShadowKnobTest, ASceneWithoutCascadesHasNoLevelsAndRefusesAResolution) {
    const Scene scene = scene_file("s0.json");  // the same light, no shadows
    StereoRenderer renderer(ctx(), small(), scene, RendererOptions{});
    EXPECT_EQ(renderer.shadow_resolution(), 0u);
    EXPECT_EQ(ShadowResolutionKnob(renderer).level_count(), 1);
    EXPECT_THROW(renderer.set_shadow_resolution(1024), std::logic_error);
}

}  // namespace
}  // namespace parallax
