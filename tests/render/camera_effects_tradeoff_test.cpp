// The dof and motion_blur knobs of `parallax tradeoff` (runtime/tradeoff.cpp): more samples
// come closer to the high-sample reference. Asserted on the measured errors (a ratio of
// errors; times are not compared).
#include "base/input_error.hpp"
#include "runtime/tradeoff.hpp"
#include "tests/render/camera_effects_testing.hpp"

namespace parallax::testing {
namespace {

class CameraEffectsTradeoffTest : public VulkanTest {};

// A step plane at 2 m and a near one at 0.6 m half covering it.
Scene two_planes() {
    Scene scene;
    scene.name = "two_planes";
    add_step_plane(scene, 2.0f);
    add_emissive_square(scene, {0.25f, 0.1f, -0.6f}, 0.3f, glm::vec3(0.5f, 0.8f, 0.3f));
    return scene;
}

// The error of `few` and `many` samples of the knob's ladder against its reference.
std::pair<double, double> errors(vk::VulkanContext& ctx, const Scene& scene, TradeoffKnob knob, int few, int many) {
    auto setting = [&](int samples) {
        for (const TradeoffSetting& s : tradeoff_ladder(knob, scene))
            if ((s.dof ? s.dof->samples : s.motion_blur->samples) == samples) return s;
        ADD_FAILURE() << samples << " samples are not on the ladder";
        return TradeoffSetting{};
    };
    TradeoffRun run;
    run.knob = knob;
    run.scale = 1.0f;
    run.frames = 1;
    const std::vector<SettingMeasurement> m = measure_settings(
        ctx, camera_test_hmd(96), scene, run, {tradeoff_reference(knob, scene), setting(few), setting(many)});
    EXPECT_EQ(m[0].error.rmse, 0.0);
    EXPECT_GT(m.at(1).cost_ms, 0.0);  // the knob's passes ran and were timed
    return {m[1].error.rmse, m[2].error.rmse};
}

TEST_F(CameraEffectsTradeoffTest, MoreDofSamplesComeCloserToTheReference) {
    Scene scene = two_planes();
    scene.effects.dof = DofEffect{};
    scene.effects.dof->focus_m = 0.6f;  // the step plane out of focus (a uniform square shows no blur)
    scene.effects.dof->aperture_m = 0.08f;
    require_knob_target(TradeoffKnob::Dof, scene);
    const auto [few, many] = errors(ctx(), scene, TradeoffKnob::Dof, 4, 64);
    ASSERT_GT(few, 0.0);
    EXPECT_LT(many / few, 0.7) << "4 samples: " << few << ", 64: " << many;
}

TEST_F(CameraEffectsTradeoffTest, MoreMotionBlurSamplesComeCloserToTheReference) {
    Scene scene = two_planes();
    scene.effects.motion_blur = MotionBlurEffect{};
    require_knob_target(TradeoffKnob::MotionBlur, scene);
    const auto [few, many] = errors(ctx(), scene, TradeoffKnob::MotionBlur, 2, 16);
    ASSERT_GT(few, 0.0);
    EXPECT_LT(many / few, 0.7) << "2 samples: " << few << ", 16: " << many;
}

TEST(CameraEffectsTradeoff, SceneWithoutTheEffectIsRefused) {
    const Scene scene = two_planes();
    EXPECT_THROW(require_knob_target(TradeoffKnob::Dof, scene), InputError);
    EXPECT_THROW(require_knob_target(TradeoffKnob::MotionBlur, scene), InputError);
    EXPECT_EQ(parse_tradeoff_knob("dof"), TradeoffKnob::Dof);
    EXPECT_EQ(parse_tradeoff_knob("motion_blur"), TradeoffKnob::MotionBlur);
}

}  // namespace
}  // namespace parallax::testing
