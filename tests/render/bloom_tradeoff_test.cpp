// The bloom knob of `parallax tradeoff` (runtime/tradeoff.cpp) on a glowing square: the
// importance-sampled taps reach the uniform scheme's error with fewer taps. Asserted on the
// measured errors against the high-tap reference (a ratio of errors; times are not compared).
#include "runtime/tradeoff.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

class BloomTradeoffTest : public VulkanTest {};

TEST_F(BloomTradeoffTest, ImportanceSampledTapsReachTheUniformErrorWithFewerTaps) {
    // σ = 5° is ≈ 2.8 texels of the ¼-size bloom image here: 9 uniform taps (±4 texels) cut
    // the Gaussian off at ±1.4σ, while importance-sampled taps always span the whole kernel.
    const EyeFov fov{-0.5f, 0.5f, 0.5f, -0.5f};
    const HmdProfile hmd = small_hmd(128, 128, fov, fov, 0.0f);
    Scene scene;
    scene.name = "glowing_square";
    scene.background = glm::vec3(0.2f);
    add_emissive_square(scene, {0.0f, 0.0f, -2.0f}, 0.1f, glm::vec3(30.0f));
    scene.effects.tonemap = TonemapEffect{};
    scene.effects.bloom = BloomEffect{};
    scene.effects.bloom->sigma_deg = 5.0f;
    require_knob_target(TradeoffKnob::Bloom, scene);

    auto setting = [&](int taps, bool importance) {
        for (const TradeoffSetting& s : tradeoff_ladder(TradeoffKnob::Bloom, scene))
            if (s.bloom->taps == taps && s.bloom->importance_sampled == importance) return s;
        ADD_FAILURE() << taps << " taps are not on the ladder";
        return TradeoffSetting{};
    };
    TradeoffRun run;
    run.knob = TradeoffKnob::Bloom;
    run.scale = 1.0f;
    run.frames = 1;
    const std::vector<SettingMeasurement> m =
        measure_settings(ctx(), hmd, scene, run,
                         {tradeoff_reference(TradeoffKnob::Bloom, scene), setting(9, false), setting(5, true),
                          setting(7, true)});
    const double uniform_9 = m[1].error.rmse;
    ASSERT_GT(uniform_9, 0.0);
    const double best_fewer = std::min(m[2].error.rmse, m[3].error.rmse);
    EXPECT_LE(best_fewer / uniform_9, 1.0) << "importance 5: " << m[2].error.rmse << ", 7: " << m[3].error.rmse
                                           << ", uniform 9: " << uniform_9;
    std::printf("rmse: uniform 9 %.3g, importance 5 %.3g, importance 7 %.3g\n", uniform_9, m[2].error.rmse,
                m[3].error.rmse);
}

}  // namespace
}  // namespace parallax::testing
