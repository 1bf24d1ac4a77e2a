// The bloom knob of `parallax tradeoff` (runtime/tradeoff.cpp) on a glowing square: the
// importance-sampled taps reach the uniform scheme's error with fewer taps. Asserted on the
// measured errors against the high-tap reference (a ratio of errors; times are not compared).
#include "runtime/tradeoff.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

// A glowing square on a 128² headset of tangent span 1 per eye: the ¼-size bloom image has
// 32 texels per radian, so σ = s° is s·π/180·32 ≈ 0.56·s texels.
class BloomTradeoffTest : public VulkanTest {
protected:
    const EyeFov fov_{-0.5f, 0.5f, 0.5f, -0.5f};
    const HmdProfile hmd_ = small_hmd(128, 128, fov_, fov_, 0.0f);

    Scene glowing_square(float sigma_deg) const {
        Scene scene;
        scene.name = "glowing_square";
        scene.background = glm::vec3(0.2f);
        add_emissive_square(scene, {0.0f, 0.0f, -2.0f}, 0.1f, glm::vec3(30.0f));
        scene.effects.tonemap = TonemapEffect{};
        scene.effects.bloom = BloomEffect{};
        scene.effects.bloom->sigma_deg = sigma_deg;
        require_knob_target(TradeoffKnob::Bloom, scene);
        return scene;
    }
    static TradeoffSetting setting(const Scene& scene, int taps, bool importance) {
        for (const TradeoffSetting& s : tradeoff_ladder(TradeoffKnob::Bloom, scene))
            if (s.bloom->taps == taps && s.bloom->importance_sampled == importance) return s;
        ADD_FAILURE() << taps << " taps are not on the ladder";
        return TradeoffSetting{};
    }
    // Errors against the 255-tap reference, in the order given (the reference first).
    std::vector<SettingMeasurement> measure(const Scene& scene, std::vector<TradeoffSetting> settings) {
        TradeoffRun run;
        run.knob = TradeoffKnob::Bloom;
        run.scale = 1.0f;
        run.frames = 1;
        settings.insert(settings.begin(), tradeoff_reference(TradeoffKnob::Bloom, scene));
        return measure_settings(ctx(), hmd_, scene, run, settings);
    }
};

// σ = 2.5° ≈ 1.4 texels, the default's size in texels: the importance-sampled taps' linear
// interpolation adds 1/6 texel² of blur, a bias more taps do not remove. With the taps on
// σ'² = σ² − 1/6, 25 taps have 0.05× the error of 3 (measured 0.0044 vs 0.088); on σ itself
// only 0.35× (0.0215 vs 0.061: the bias left), so the ratio asserted is 0.15.
TEST_F(BloomTradeoffTest, ImportanceSampledErrorFallsWithTapsAtASmallSigma) {
    const Scene scene = glowing_square(2.5f);
    const std::vector<SettingMeasurement> m = measure(scene, {setting(scene, 3, true), setting(scene, 25, true)});
    std::printf("rmse at sigma 1.4 texels: importance 3 %.3g, importance 25 %.3g\n", m[1].error.rmse, m[2].error.rmse);
    EXPECT_LT(m[2].error.rmse, 0.15 * m[1].error.rmse);
}

// σ = 0.5° ≈ 0.28 texel: σ² < 1/6, nothing is left for the taps to spread, and the
// importance-sampled pass takes the uniform taps: the same image.
TEST_F(BloomTradeoffTest, BelowTheInterpolationVarianceImportanceSamplingIsTheUniformScheme) {
    const Scene scene = glowing_square(0.5f);
    const std::vector<SettingMeasurement> m = measure(scene, {setting(scene, 9, false), setting(scene, 9, true)});
    EXPECT_EQ(m[1].error.rmse, m[2].error.rmse);
}

TEST_F(BloomTradeoffTest, ImportanceSampledTapsReachTheUniformErrorWithFewerTaps) {
    // σ = 5° is ≈ 2.8 texels of the ¼-size bloom image here: 9 uniform taps (±4 texels) cut
    // the Gaussian off at ±1.4σ, while importance-sampled taps always span the whole kernel.
    const Scene scene = glowing_square(5.0f);
    const std::vector<SettingMeasurement> m =
        measure(scene, {setting(scene, 9, false), setting(scene, 5, true), setting(scene, 7, true)});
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
