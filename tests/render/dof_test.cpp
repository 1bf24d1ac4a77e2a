// Depth of field (section 4.3 of the algorithms digest) through the real renderer: the
// HDR image the tone mapper reads (`--hdr`), against the thin lens computed here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "render/passes/dof_pass.hpp"
#include "tests/render/camera_effects_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kPlaneZ = 2.0f;

Scene step_scene(std::optional<DofEffect> dof) {
    Scene scene;
    scene.name = "dof_step";
    add_step_plane(scene, kPlaneZ);
    scene.effects.dof = dof;
    return scene;
}

DofEffect lens(float focus_m, float aperture_m, int samples) {
    DofEffect dof;
    dof.focus_m = focus_m;
    dof.aperture_m = aperture_m;
    dof.samples = samples;
    return dof;
}

// The thin lens's blur radius at distance z for focus P and aperture D, as an angle in
// tangent units: the circle of confusion D·d·|1/P − 1/z| on a sensor at d, halved, over d.
double thin_lens_radius(double z, double focus, double aperture) { return 0.5 * aperture * std::abs(1.0 / focus - 1.0 / z); }

class DofTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

TEST_P(DofTest, FocusPlaneIsIdentity) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const HdrFrame sharp = render_hdr_frame(ctx(), hmd, step_scene(std::nullopt), GetParam());
    // A wide aperture, so anything but r = 0 at the focus plane would spread the edge.
    const HdrFrame focused = render_hdr_frame(ctx(), hmd, step_scene(lens(kPlaneZ, 0.05f, 64)), GetParam());
    const auto& names = focused.stats.passes;
    EXPECT_TRUE(std::any_of(names.begin(), names.end(), [](const PassTime& p) { return p.pass == "dof"; }));
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        float worst = 0.0f;
        for (size_t i = 0; i < sharp.images.hdr[eye].size(); ++i)
            worst = std::max(worst, std::abs(focused.images.hdr[eye][i] - sharp.images.hdr[eye][i]) /
                                        std::max(sharp.images.hdr[eye][i], 1e-6f));
        EXPECT_LE(worst, 1e-3f) << "eye " << eye;
        // The edge is there to be spread: the check above would see any blur.
        EXPECT_NEAR(quartile_width(row_profile(sharp.images, eye)), 0.0, 1.0);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(DofTest, OutOfFocusEdgeSpreadsByTheThinLensRadius) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const float focus = 0.5f, aperture = 0.05f;
    const HdrFrame blurred = render_hdr_frame(ctx(), hmd, step_scene(lens(focus, aperture, 256)), GetParam());
    const double sigma_px = thin_lens_radius(kPlaneZ, focus, aperture) * pixels_per_tangent(kSize);
    ASSERT_GT(sigma_px, 3.0);  // a spread the measurement resolves
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        const double width = quartile_width(row_profile(blurred.images, eye));
        EXPECT_NEAR(width / (2.0 * 0.6745 * sigma_px), 1.0, 0.12) << "eye " << eye << ": σ " << sigma_px << " px";
        std::printf("eye %u: quartile width %.3f px, thin lens %.3f px\n", eye, width, 2.0 * 0.6745 * sigma_px);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A sharp bright square at the focus distance in front of a dim plane far out of focus:
// the plane's pixels next to the square gather only their own depth (the square's samples
// are rejected), so the square does not bleed into the blurred background.
TEST_P(DofTest, SharpForegroundDoesNotBleedIntoTheBackground) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    Scene scene;
    scene.name = "dof_bleed";
    add_emissive_square(scene, {0.0f, 0.0f, -kPlaneZ}, 12.0f, glm::vec3(kStepDim));
    add_emissive_square(scene, {0.0f, 0.0f, -0.5f}, 0.1f, glm::vec3(kStepBright));  // ≈ 23 px wide
    scene.effects.dof = lens(0.5f, 0.05f, 64);  // the plane's σ ≈ 4.4 px
    const HdrFrame frame = render_hdr_frame(ctx(), hmd, scene, GetParam());
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        const std::vector<double> row = row_profile(frame.images, eye, 2);
        const double right_edge = crossing(row, 0.5 * (kStepBright + kStepDim));
        ASSERT_TRUE(std::isfinite(right_edge));
        // From the first plane pixel on, the background is exactly the plane's radiance.
        for (size_t x = size_t(right_edge) + 1; x < row.size(); ++x) EXPECT_NEAR(row[x], kStepDim, 1e-3) << "x " << x;
        // and the square itself stays sharp (in focus): its edge is one pixel wide.
        EXPECT_NEAR(row[size_t(right_edge) - 1], kStepBright, 1e-3);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// The same lens at half the render scale blurs by the same angle: half the pixels.
TEST_P(DofTest, SpreadIsAnAngleAtEveryRenderScale) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const Scene scene = step_scene(lens(0.5f, 0.05f, 256));
    const HdrFrame full = render_hdr_frame(ctx(), hmd, scene, GetParam(), 1.0f);
    const HdrFrame half = render_hdr_frame(ctx(), hmd, scene, GetParam(), 0.5f);
    ASSERT_EQ(half.images.hdr_width, kSize / 2);
    const uint32_t eye = 0;
    const double ratio = quartile_width(row_profile(half.images, eye)) / quartile_width(row_profile(full.images, eye));
    EXPECT_NEAR(ratio, 0.5, 0.08);
}

// Upstream NaN, ±Inf and 1e6 and depths from 1 cm to 10 km stay finite through the gather.
TEST_P(DofTest, ExtremesStayFinite) {
    const HmdProfile hmd = camera_test_hmd(64);
    Scene scene;
    scene.name = "dof_extremes";
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    add_emissive_square(scene, {0.0f, 0.0f, -1e4f}, 2e4f, glm::vec3(1e6f));       // 10 km, fills the view
    add_emissive_square(scene, {-0.003f, 0.0f, -0.011f}, 0.004f, glm::vec3(inf));  // 1.1 cm
    add_emissive_square(scene, {0.003f, 0.0f, -0.011f}, 0.004f, glm::vec3(nan));
    add_emissive_square(scene, {0.0f, 0.3f, -1.0f}, 0.3f, glm::vec3(-inf));
    for (float focus : {0.01f, 1.0f, 1e4f}) {
        scene.effects.dof = lens(focus, 0.1f, 32);
        const HdrFrame frame = render_hdr_frame(ctx(), hmd, scene, GetParam());
        for (uint32_t eye : judged_eyes(ctx(), GetParam()))
            EXPECT_TRUE(all_finite_nonnegative(frame.images.hdr[eye])) << "focus " << focus << " eye " << eye;
    }
}

INSTANTIATE_TEST_SUITE_P(StereoModes, DofTest, ::testing::Values(StereoMode::TwoPass, StereoMode::Multiview), mode_name);

// "focus_m": "auto": the eyes' centre rays meet where they converge; parallel or
// diverging ones focus at the far limit.
TEST(DofVergence, CentreRaysMeetAtTheVergenceDistance) {
    const float ipd = 0.064f, distance = 1.5f;
    // Each eye's image centre (the midpoint of its tangents) `inward` toward the midline.
    const float inward = 0.5f * ipd / distance, half = 0.5f;
    auto fov = [&](float centre) { return EyeFov{std::atan(centre - half), std::atan(centre + half), 0.5f, -0.5f}; };
    HmdProfile hmd = small_hmd(32, 32, fov(inward), fov(-inward), ipd);
    EXPECT_NEAR(vergence_distance(eye_views(hmd, Pose{})), distance, 1e-3);
    hmd.fov = {kCameraTestFov, kCameraTestFov};
    EXPECT_EQ(vergence_distance(eye_views(hmd, Pose{})), kMaxFocusM);  // parallel
    hmd.fov = {EyeFov{-0.6f, 0.4f, 0.5f, -0.5f}, EyeFov{-0.4f, 0.6f, 0.5f, -0.5f}};
    EXPECT_EQ(vergence_distance(eye_views(hmd, Pose{})), kMaxFocusM);  // canted outward
}

// The budget: everything but the composite at ≤ ¼ of the render pixels. The work
// counters (pipeline statistics) count the fragments each pass shades: `dof` and
// `motion_blur` shade their half-size images (both eyes), the composite every render pixel.
class CameraEffectsSizeTest : public VulkanTest {};

TEST_F(CameraEffectsSizeTest, DofAndMotionBlurShadeAQuarterOfTheRenderPixels) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    Scene scene = step_scene(lens(0.5f, 0.05f, 8));
    scene.effects.motion_blur = MotionBlurEffect{};
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.distortion = false;
    options.work_counters = true;
    StereoRenderer renderer(ctx(), hmd, scene, options);
    const FrameStats stats = renderer.render(Pose{}, 1'000'000'000);
    const double render_pixels = 2.0 * kSize * kSize;  // both eyes
    std::map<std::string, double> shaded;
    for (const PassCounters& c : stats.pass_counters) shaded[c.pass] += double(c.fragment_shader_invocations);
    ASSERT_TRUE(shaded.count("dof") && shaded.count("motion_blur") && shaded.count("composite"));
    for (const char* pass : {"dof", "motion_blur"}) {
        EXPECT_GE(shaded[pass] / render_pixels, 0.2) << pass << ": every half-size texel is shaded";
        EXPECT_LE(shaded[pass] / render_pixels, 0.3) << pass;
    }
    EXPECT_GE(shaded["composite"] / render_pixels, 0.95);
}

}  // namespace
}  // namespace parallax::testing
