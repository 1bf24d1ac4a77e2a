// Motion blur (section 4.4 of the algorithms digest) through the real renderer: two
// frames a refresh apart, the second one's HDR image (`--hdr`) against the motion
// computed here from the poses and transforms.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

#include <glm/gtc/matrix_transform.hpp>

#include "render/passes/motion_blur_pass.hpp"
#include "tests/render/camera_effects_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 128;
constexpr float kPlaneZ = 2.0f;
constexpr int64_t kFrameNs = 11'111'111;  // 90 Hz
constexpr double kFrameS = kFrameNs * 1e-9;

Scene step_scene(std::optional<MotionBlurEffect> blur) {
    Scene scene;
    scene.name = "motion_step";
    add_step_plane(scene, kPlaneZ);
    scene.effects.motion_blur = blur;
    return scene;
}

MotionBlurEffect shutter(bool head_motion, int samples = 32, float exposure_s = 0.008f) {
    MotionBlurEffect blur;
    blur.exposure_s = exposure_s;
    blur.samples = samples;
    blur.head_motion = head_motion;
    return blur;
}

Pose yawed(double degrees) {
    Pose pose;
    pose.orientation = glm::angleAxis(glm::radians(degrees), glm::dvec3(0, 1, 0));
    return pose;
}

// Frame 1 at `first`, then `between` (moves instances), frame 2 at `second` `dt_ns`
// later: frame 2's images.
HdrFrame two_frames(vk::VulkanContext& ctx, const HmdProfile& hmd, Scene& scene, StereoMode mode, const Pose& first,
                    const Pose& second, int64_t dt_ns, const std::function<void(Scene&)>& between = {}) {
    RendererOptions options;
    options.stereo = mode;
    options.distortion = false;
    options.hdr_output = true;
    StereoRenderer renderer(ctx, hmd, scene, options);
    const int64_t t0 = 1'000'000'000;
    renderer.render(first, t0);
    if (between) between(scene);
    HdrFrame frame;
    frame.stats = renderer.render(second, t0 + dt_ns);
    frame.images = renderer.read_back();
    return frame;
}

// Where the step's edge (x = 0 on the plane) lies in eye 0's image, in pixels along x.
double edge_pixel(const HmdProfile& hmd, const Pose& head, float edge_x = 0.0f) {
    const EyeView eye = eye_views(hmd, head)[0];
    const glm::vec4 clip = eye.projection * eye.view * glm::vec4(edge_x, 0.0f, -kPlaneZ, 1.0f);
    return (clip.x / clip.w * 0.5 + 0.5) * hmd.eye_resolution[0];
}

float worst_relative_difference(const std::vector<float>& a, const std::vector<float>& b) {
    float worst = 0.0f;
    for (size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(b[i], 1e-6f));
    return worst;
}

class MotionBlurTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

// Nothing moves: every pixel is left exactly as it was, with or without head motion.
TEST_P(MotionBlurTest, NoMotionIsIdentity) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    Scene sharp_scene = step_scene(std::nullopt);
    const HdrFrame sharp = two_frames(ctx(), hmd, sharp_scene, GetParam(), yawed(5), yawed(5), kFrameNs);
    for (bool head_motion : {false, true}) {
        Scene scene = step_scene(shutter(head_motion));
        const HdrFrame still = two_frames(ctx(), hmd, scene, GetParam(), yawed(5), yawed(5), kFrameNs);
        const auto& passes = still.stats.passes;
        EXPECT_TRUE(std::any_of(passes.begin(), passes.end(), [](const PassTime& p) { return p.pass == "motion_blur"; }));
        for (uint32_t eye : judged_eyes(ctx(), GetParam()))
            EXPECT_LE(worst_relative_difference(still.images.hdr[eye], sharp.images.hdr[eye]), 1e-3f)
                << "eye " << eye << " head_motion " << head_motion;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A 600°/s head turn: by default the image is what a still frame at the new pose shows;
// with head motion the edge spreads over the turn's trail (a box of exposure/Δt of the
// edge's motion in the image: 25 %–75 % width = half the trail).
TEST_P(MotionBlurTest, HeadRotationBlursOnlyWithHeadMotion) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const double degrees = 600.0 * kFrameS;
    Scene sharp_scene = step_scene(std::nullopt);
    const HdrFrame sharp = two_frames(ctx(), hmd, sharp_scene, GetParam(), yawed(0), yawed(degrees), kFrameNs);
    Scene comfort_scene = step_scene(shutter(false));
    const HdrFrame comfort = two_frames(ctx(), hmd, comfort_scene, GetParam(), yawed(0), yawed(degrees), kFrameNs);
    Scene blurred_scene = step_scene(shutter(true));
    const HdrFrame blurred = two_frames(ctx(), hmd, blurred_scene, GetParam(), yawed(0), yawed(degrees), kFrameNs);
    const double trail = std::abs(edge_pixel(hmd, yawed(degrees)) - edge_pixel(hmd, yawed(0))) * 0.008 / kFrameS;
    ASSERT_GT(trail, 6.0);
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        EXPECT_LE(worst_relative_difference(comfort.images.hdr[eye], sharp.images.hdr[eye]), 1e-3f) << "eye " << eye;
        const double width = quartile_width(row_profile(blurred.images, eye));
        EXPECT_NEAR(width / (0.5 * trail), 1.0, 0.15) << "eye " << eye << ": trail " << trail << " px";
        std::printf("head turn, eye %u: quartile width %.3f px, half trail %.3f px\n", eye, width, 0.5 * trail);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// The plane moves 0.3 m to the right between the frames, the head stays: the edge spreads
// over the object's trail whether or not head motion counts.
TEST_P(MotionBlurTest, MovingObjectBlursAlongItsMotion) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const float shift = 0.3f;
    const double trail = (edge_pixel(hmd, Pose{}, shift) - edge_pixel(hmd, Pose{})) * 0.008 / kFrameS;
    auto move = [&](Scene& s) {
        for (Instance& inst : s.instances) inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(shift, 0, 0)) * inst.world;
    };
    for (bool head_motion : {false, true}) {
        Scene scene = step_scene(shutter(head_motion));
        const HdrFrame frame = two_frames(ctx(), hmd, scene, GetParam(), Pose{}, Pose{}, kFrameNs, move);
        for (uint32_t eye : judged_eyes(ctx(), GetParam()))
        {
            const double width = quartile_width(row_profile(frame.images, eye));
            EXPECT_NEAR(width / (0.5 * trail), 1.0, 0.15)
                << "eye " << eye << " head_motion " << head_motion << ": trail " << trail << " px";
            std::printf("moving plane, eye %u: quartile width %.3f px, half trail %.3f px\n", eye, width, 0.5 * trail);
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// Δt = 0 (the same display time again) and a first frame: no time passed, no trail.
TEST_P(MotionBlurTest, ZeroIntervalChangesNothing) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    Scene sharp_scene = step_scene(std::nullopt);
    const HdrFrame sharp = two_frames(ctx(), hmd, sharp_scene, GetParam(), yawed(0), yawed(6.7), 0);
    Scene scene = step_scene(shutter(true));
    const HdrFrame frame = two_frames(ctx(), hmd, scene, GetParam(), yawed(0), yawed(6.7), 0);
    for (uint32_t eye : judged_eyes(ctx(), GetParam()))
        EXPECT_LE(worst_relative_difference(frame.images.hdr[eye], sharp.images.hdr[eye]), 1e-3f) << "eye " << eye;
    EXPECT_FLOAT_EQ(shutter_fraction(0.008, 0.0), 0.0f);
    EXPECT_FLOAT_EQ(shutter_fraction(0.008, 0.016), 0.5f);
    EXPECT_FLOAT_EQ(shutter_fraction(0.05, 0.011), 1.0f);
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// NaN, ±Inf and 1e6 radiance, 1 cm and 10 km, a 600°/s turn and a fast object: finite.
TEST_P(MotionBlurTest, ExtremesStayFinite) {
    const HmdProfile hmd = camera_test_hmd(64);
    Scene scene;
    scene.name = "motion_extremes";
    const float inf = std::numeric_limits<float>::infinity(), nan = std::numeric_limits<float>::quiet_NaN();
    add_emissive_square(scene, {0.0f, 0.0f, -1e4f}, 2e4f, glm::vec3(1e6f));
    add_emissive_square(scene, {-0.003f, 0.0f, -0.011f}, 0.004f, glm::vec3(inf));
    add_emissive_square(scene, {0.003f, 0.0f, -0.011f}, 0.004f, glm::vec3(nan));
    add_emissive_square(scene, {0.0f, 0.3f, -1.0f}, 0.3f, glm::vec3(-inf));
    scene.effects.motion_blur = shutter(true, 16, 0.5f);
    auto move = [](Scene& s) {
        for (Instance& inst : s.instances) inst.world = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f, 0, 0.005f)) * inst.world;
    };
    const HdrFrame frame = two_frames(ctx(), hmd, scene, GetParam(), yawed(0), yawed(600.0 * kFrameS), kFrameNs, move);
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) EXPECT_TRUE(all_finite_nonnegative(frame.images.hdr[eye])) << eye;
}

INSTANTIATE_TEST_SUITE_P(StereoModes, MotionBlurTest, ::testing::Values(StereoMode::TwoPass, StereoMode::Multiview),
                         mode_name);

}  // namespace
}  // namespace parallax::testing
