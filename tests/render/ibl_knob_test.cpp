// The governor's environment-lighting knob (runtime/ibl_knob.hpp, shaders/brdf.glsl
// IBL_LEVEL) on real frames (lavapipe, validation on): each level takes effect at the next
// frame (the forward pipelines rebuilt) and renders, bit for bit and in both stereo modes,
// what a renderer built at that level renders, and not the start's; the analytic BRDF fit
// stays near the split sum's table and the irradiance reflection departs further; a scene
// without an environment has nothing to lower. replays/scenes/royal_ibl.json (the default
// glTF scene in a captured environment) at 96² per eye.
#include <gtest/gtest.h>

#include <cstdlib>
#include <stdexcept>

#include "runtime/ibl_knob.hpp"
#include "tests/render/knob_testing.hpp"

namespace parallax {
namespace {

using testing::eye_height_frame;
using testing::VulkanTest;

Scene royal_ibl() { return testing::scene_file("royal_ibl.json"); }

HmdProfile small() { return testing::knob_hmd(96); }

double mean_channel_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    double sum = 0.0;
    for (size_t i = 0; i < a.size(); ++i) sum += std::abs(int(a[i]) - int(b[i]));
    return sum / double(a.size());
}

class IblKnobTest : public VulkanTest {};

TEST_F(IblKnobTest, EachLevelRendersAsARendererBuiltAtIt) {
    const Scene scene = royal_ibl();
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        RendererOptions options;
        options.stereo = mode;
        StereoRenderer renderer(ctx(), small(), scene, options);
        IblKnob knob(renderer);
        ASSERT_EQ(knob.level_count(), 3);
        const std::vector<int> eyes = testing::eyes_to_check(ctx(), mode);
        const StereoImages start = eye_height_frame(renderer);
        for (int level : {1, 2}) {
            SCOPED_TRACE("level " + std::to_string(level));
            knob.set_level(level);
            const StereoImages lowered = eye_height_frame(renderer);
            EXPECT_EQ(renderer.ibl_level(), level);
            RendererOptions at_level = options;
            at_level.ibl_level = level;
            StereoRenderer built(ctx(), small(), scene, at_level);
            testing::expect_rendered_as_built(eyes, start, lowered, eye_height_frame(built));
        }
        knob.set_level(0);
        testing::expect_back_at_start(eyes, start, eye_height_frame(renderer));
    }
}

// The fit is Karis' to the same table the split sum reads, so level 1 moves the image
// little; level 2 reads every reflection from the roughest lobe, which the glossy
// surfaces of the scene show. Bounds measured 2026-12-17 (see the figures in
// docs/rendering.md, "Image-based lighting", "The governor's knob").
TEST_F(IblKnobTest, TheAnalyticFitStaysNearTheTableAndTheIrradianceReflectionDepartsFurther) {
    const Scene scene = royal_ibl();
    double mean[3] = {};
    StereoImages images[3];
    for (int level : {0, 1, 2}) {
        RendererOptions options;
        options.ibl_level = level;
        StereoRenderer renderer(ctx(), small(), scene, options);
        images[level] = eye_height_frame(renderer);
    }
    for (int level : {1, 2}) mean[level] = mean_channel_difference(images[0].panel[0], images[level].panel[0]);
    std::printf("mean |level - split sum| per channel: level 1 %.3f/255, level 2 %.3f/255\n", mean[1], mean[2]);
    EXPECT_GT(mean[1], 0.0);
    EXPECT_LT(mean[1], 1.0) << "the fit is off the table by more than expected";
    EXPECT_GT(mean[2], 2.0 * mean[1]) << "the irradiance reflection should depart further than the fit";
}

TEST_F(IblKnobTest, AFrameWithoutEnvironmentLightingHasNothingToLower) {
    Scene scene = royal_ibl();
    scene.environment.kind = Environment::Kind::None;
    StereoRenderer renderer(ctx(), small(), scene, RendererOptions{});
    IblKnob knob(renderer);
    EXPECT_EQ(knob.level_count(), 1);
    EXPECT_EQ(renderer.ibl_level_count(), 1);
    EXPECT_THROW(renderer.set_ibl_level(1), std::logic_error);
}

}  // namespace
}  // namespace parallax
