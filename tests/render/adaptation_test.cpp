// Eye adaptation through the renderer: Δt comes from the frames' predicted display times
// (StereoRenderer::render(head, display_time_ns)), one exposure serves both eyes, and the
// meter counts both eyes' pixels. Real forward renders, validation on, both stereo modes.
#include <cmath>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

constexpr double kReached = 0.63212055882855767;  // 1 − e^−1: the step response at t = τ

// Looking down −Z the eyes see a bright emissive wall; looking down +Z, the dim background.
Scene bright_wall_scene() {
    Scene scene;
    scene.background = glm::vec3(0.02f);
    add_emissive_square(scene, glm::vec3(0, 0, -1), 8.0f, glm::vec3(4.0f));
    scene.effects.tonemap = TonemapEffect{};
    return scene;
}

Pose looking_back() {
    Pose pose;
    pose.orientation = glm::angleAxis(glm::pi<double>(), glm::dvec3(0, 1, 0));
    return pose;
}

HmdProfile tiny_hmd() {
    const EyeFov fov{-0.6f, 0.6f, 0.6f, -0.6f};
    return small_hmd(16, 16, fov, fov);
}

class AdaptationTest : public VulkanTest {};

TEST_F(AdaptationTest, AnEffectNotAskedForAddsNoPass) {
    Scene scene = bright_wall_scene();
    scene.effects.tonemap.reset();
    StereoRenderer plain(ctx(), tiny_hmd(), scene, RendererOptions{});
    // Nothing reads the HDR image: the forward pass writes the display image, no composite.
    EXPECT_EQ(plain.pass_names(), (std::vector<std::string>{"forward", "lens_mesh"}));
    EXPECT_FALSE(plain.render(Pose{}).exposure);
    scene.effects.tonemap = TonemapEffect{};
    StereoRenderer mapped(ctx(), tiny_hmd(), scene, RendererOptions{});
    EXPECT_EQ(mapped.pass_names(),
              (std::vector<std::string>{"forward", "luminance", "exposure", "composite", "lens_mesh"}));
    EXPECT_TRUE(mapped.render(Pose{}).exposure);
}

// The step response reaches 1 − 1/e at t = τ, at every refresh rate, in both directions,
// with τ chosen by direction (dark -> bright faster).
TEST_F(AdaptationTest, StepResponseReaches63PercentAtTauAtEveryRefreshRate) {
    const Scene scene = bright_wall_scene();
    const TonemapEffect& t = *scene.effects.tonemap;
    // The response is a property of the one adaptation state, so it holds in multiview
    // too, even where the device renders view 1 wrongly (its metered values then differ).
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        RendererOptions options;
        options.stereo = mode;
        StereoRenderer renderer(ctx(), tiny_hmd(), scene, options);
        for (double hz : {30.0, 60.0, 90.0, 120.0})
            for (bool to_bright : {true, false}) {
                const double tau = to_bright ? t.adaptation.dark_to_bright_s : t.adaptation.bright_to_dark_s;
                const Pose from = to_bright ? looking_back() : Pose{}, to = to_bright ? Pose{} : looking_back();
                const int64_t period_ns = std::llround(1e9 / hz);
                // Display time 0 is before the previous frame's (or the first): it snaps.
                const Exposure start = *renderer.render(from, 0).exposure;
                EXPECT_EQ(start.adapted_luminance, start.frame_luminance);
                const int frames = int(std::lround(tau * hz));
                Exposure now{};
                for (int i = 1; i <= frames; ++i) now = *renderer.render(to, int64_t(i) * period_ns).exposure;
                const double reached = (now.adapted_luminance - start.frame_luminance) /
                                       (now.frame_luminance - start.frame_luminance);
                EXPECT_NEAR(reached / kReached, 1.0, 0.02)
                    << hz << " Hz, " << (to_bright ? "dark -> bright" : "bright -> dark") << ", " << to_string(mode);
            }
    }
}

TEST_F(AdaptationTest, ZeroDeltaTimeChangesNothingAndAPauseSnaps) {
    const Scene scene = bright_wall_scene();  // the renderer keeps a reference
    StereoRenderer renderer(ctx(), tiny_hmd(), scene, RendererOptions{});
    const Exposure dark = *renderer.render(looking_back(), 0).exposure;
    const Exposure same_instant = *renderer.render(Pose{}, 0).exposure;
    EXPECT_EQ(same_instant.adapted_luminance, dark.adapted_luminance) << "Δt = 0";
    EXPECT_GT(same_instant.frame_luminance, 10.0 * dark.frame_luminance);
    const Exposure next = *renderer.render(Pose{}, 11'111'111).exposure;
    EXPECT_GT(next.adapted_luminance, dark.adapted_luminance);
    EXPECT_LT(next.adapted_luminance, next.frame_luminance);
    const Exposure after_pause = *renderer.render(looking_back(), 10'011'111'111).exposure;  // 10 s later
    EXPECT_EQ(after_pause.adapted_luminance, after_pause.frame_luminance) << "a 10 s pause snaps";
    EXPECT_NEAR(renderer.time_jump_s(), 4.0, 1e-6);  // 5 τ of the slower direction (0.8 s)
    const Exposure back_in_time = *renderer.render(Pose{}, 0).exposure;
    EXPECT_EQ(back_in_time.adapted_luminance, back_in_time.frame_luminance) << "a jump back snaps";
}

// No IPD and equal fovs: both eyes see the same image, and with one exposure for both
// their tone-mapped panels are bit-identical, in both stereo modes.
TEST_F(AdaptationTest, BothEyesAreMappedWithTheSameExposure) {
    Scene scene = lit_boxes_scene();
    scene.effects.tonemap = TonemapEffect{};
    const EyeFov fov{-0.6f, 0.6f, 0.6f, -0.6f};
    const bool multiview_ok = multiview_renders_correctly(ctx());
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        RendererOptions options;
        options.stereo = mode;
        Pose head;
        head.position = glm::dvec3(0, 1, 4);
        const StereoImages images = render_once(ctx(), small_hmd(48, 48, fov, fov, 0.0f), scene, head, options);
        if (mode == StereoMode::Multiview && !multiview_ok) continue;  // ran, validation on
        EXPECT_EQ(images.panel[0], images.panel[1]) << to_string(mode);
        int lit = 0;
        for (size_t i = 0; i < images.panel[0].size(); i += 4) lit += images.panel[0][i] > 30;
        EXPECT_GT(lit, 100);
    }
}

// A light only the right eye sees still moves the one exposure: the meter is the
// geometric mean over both eyes' pixels of the image that enters tone mapping.
TEST_F(AdaptationTest, TheExposureCountsALightSeenOnlyByTheRightEye) {
    const EyeFov left{-0.9f, -0.1f, 0.4f, -0.4f}, right{0.1f, 0.9f, 0.4f, -0.4f};  // looking apart
    Scene scene;
    scene.background = glm::vec3(0.05f);
    scene.effects.tonemap = TonemapEffect{};
    Scene with_light = scene;
    add_emissive_square(with_light, glm::vec3(0.5f, 0, -1), 0.3f, glm::vec3(500.0f));
    const bool multiview_ok = multiview_renders_correctly(ctx());
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        RendererOptions options;
        options.stereo = mode;
        options.hdr_output = true;
        StereoRenderer renderer(ctx(), small_hmd(32, 32, left, right), with_light, options);
        const Exposure exposure = *renderer.render(Pose{}).exposure;
        const StereoImages images = renderer.read_back();
        if (mode == StereoMode::Multiview && !multiview_ok) continue;  // ran, validation on
        auto brightest = [&](uint32_t eye) {
            float m = 0.0f;
            for (size_t i = 0; i < images.hdr[eye].size(); i += 4) m = std::max(m, images.hdr[eye][i]);
            return m;
        };
        ASSERT_LT(brightest(0), 1.0f) << "the left eye does not see the light";
        ASSERT_GT(brightest(1), 100.0f) << "the right eye does";
        double sum = 0.0;
        size_t count = 0;
        for (const auto& eye : images.hdr)
            for (size_t i = 0; i < eye.size(); i += 4, ++count)
                sum += std::log(1e-12 + (0.176 * eye[i] + 0.812 * eye[i + 1] + 0.010 * eye[i + 2]) / 0.176);
        EXPECT_NEAR(exposure.frame_luminance / std::exp(sum / double(count)), 1.0, 1e-3) << to_string(mode);

        StereoRenderer dark(ctx(), small_hmd(32, 32, left, right), scene, options);
        EXPECT_GT(exposure.frame_luminance, 1.5 * dark.render(Pose{}).exposure->frame_luminance);
    }
}

}  // namespace
}  // namespace parallax::testing
