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
#include "render/passes/motion_history_pass.hpp"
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

// The HDR images of the eyes, no lens: what every test here reads.
RendererOptions hdr_options(StereoMode mode) {
    RendererOptions options;
    options.stereo = mode;
    options.distortion = false;
    options.hdr_output = true;
    return options;
}

constexpr int64_t kStartNs = 1'000'000'000;  // the first frame's display time

// Frame 1 at `first`, then `between` (moves instances), frame 2 at `second` `dt_ns`
// later: frame 2's images.
HdrFrame two_frames(vk::VulkanContext& ctx, const HmdProfile& hmd, Scene& scene, StereoMode mode, const Pose& first,
                    const Pose& second, int64_t dt_ns, const std::function<void(Scene&)>& between = {}) {
    StereoRenderer renderer(ctx, hmd, scene, hdr_options(mode));
    const int64_t t0 = kStartNs;
    renderer.render(first, t0);
    if (between) between(scene);
    HdrFrame frame;
    frame.stats = renderer.render(second, t0 + dt_ns);
    frame.images = renderer.read_back();
    return frame;
}

// Frames every `dt_ns` from t = 0 to `duration_ns`, `place(scene, t)` (seconds) before
// each, the head at `head(t)`: the last frame's images.
HdrFrame frames_over(vk::VulkanContext& ctx, const HmdProfile& hmd, Scene& scene, StereoMode mode, int64_t dt_ns,
                     int64_t duration_ns, const std::function<void(Scene&, double)>& place,
                     const std::function<Pose(double)>& head) {
    StereoRenderer renderer(ctx, hmd, scene, hdr_options(mode));
    const int64_t t0 = kStartNs;
    HdrFrame frame;
    for (int64_t t = 0; t <= duration_ns; t += dt_ns) {
        place(scene, t * 1e-9);
        frame.stats = renderer.render(head(t * 1e-9), t0 + t);
    }
    frame.images = renderer.read_back();
    return frame;
}

bool has_pass(const FrameStats& stats, const char* name) {
    return std::any_of(stats.passes.begin(), stats.passes.end(), [&](const PassTime& p) { return p.pass == name; });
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

// A bright square moving along x at `speed` (m/s) in front of a still dim plane until it
// ends at x = 0.2 m, frames every `dt_ns` for about `duration_s`: in the last frame's eye
// images, the square's light above the plane's (in pixels of its width) and how far its
// centroid lags the square's present centre (pixels), with what a box shutter gives.
struct SquareTrail {
    double excess[2] = {0.0, 0.0}, lag[2] = {0.0, 0.0};
    double square_px = 0.0, speed_px = 0.0;
    FrameStats stats;
};

// `companion_speed` > 0: a second, smaller square 0.3 m above (outside the profiled rows,
// inside the neighbourhood of the first one's tiles) moves at that speed to the same end.
SquareTrail square_trail(vk::VulkanContext& ctx, StereoMode mode, float exposure_s, float speed, int64_t dt_ns,
                         double duration_s, float companion_speed = 0.0f) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const float square_z = 1.9f, side = 0.2f, end_x = 0.2f;
    const int64_t duration_ns = int64_t(duration_s * 1e9 / double(dt_ns) + 0.5) * dt_ns;
    const float start_x = end_x - speed * float(duration_ns * 1e-9);
    auto pixel_x = [&](float x) {
        const EyeView eye = eye_views(hmd, Pose{})[0];
        const glm::vec4 clip = eye.projection * eye.view * glm::vec4(x, 0.0f, -square_z, 1.0f);
        return (clip.x / clip.w * 0.5 + 0.5) * hmd.eye_resolution[0];
    };
    Scene scene;
    scene.name = "moving_square";
    add_emissive_square(scene, {0.0f, 0.0f, -kPlaneZ}, 6.0f, glm::vec3(kStepDim));
    add_emissive_square(scene, {start_x, 0.0f, -square_z}, side, glm::vec3(kStepBright));
    const size_t square = scene.instances.size() - 1;
    const float companion_start = end_x - companion_speed * float(duration_ns * 1e-9);
    if (companion_speed > 0.0f) add_emissive_square(scene, {companion_start, 0.3f, -square_z}, 0.1f, glm::vec3(kStepBright));
    scene.effects.motion_blur = shutter(false, 16, exposure_s);
    const glm::mat4 at_start = scene.instances[square].world;
    const glm::mat4 companion_at_start = scene.instances.back().world;
    auto place = [&](Scene& s, double t) {
        s.instances[square].world = glm::translate(glm::mat4(1.0f), glm::vec3(speed * float(t), 0, 0)) * at_start;
        if (companion_speed > 0.0f)
            s.instances.back().world =
                glm::translate(glm::mat4(1.0f), glm::vec3(companion_speed * float(t), 0, 0)) * companion_at_start;
    };
    const HdrFrame frame = frames_over(ctx, hmd, scene, mode, dt_ns, duration_ns, place, [](double) { return Pose{}; });
    SquareTrail trail;
    trail.stats = frame.stats;
    trail.square_px = pixel_x(end_x + 0.5f * side) - pixel_x(end_x - 0.5f * side);
    trail.speed_px = (pixel_x(end_x) - pixel_x(start_x)) / (duration_ns * 1e-9);
    for (uint32_t eye : {0u, 1u}) {
        const std::vector<double> profile = row_profile(frame.images, eye, 4);
        double excess = 0.0, moment = 0.0;
        for (size_t x = 0; x < profile.size(); ++x) {
            const double e = (profile[x] - kStepDim) / (kStepBright - kStepDim);
            excess += e;
            moment += e * (x + 0.5);
        }
        trail.excess[eye] = excess;
        trail.lag[eye] = pixel_x(end_x) - moment / excess;
    }
    return trail;
}

// Within one frame (8 ms at 90 Hz) a square moving over the still world: its trail is drawn
// behind it on the plane (velocity dilation) and its light is conserved, so the centroid
// lags by speed × exposure / 2 and the excess light is the square's width.
TEST_P(MotionBlurTest, MovingObjectTrailsOverTheStillWorld) {
    const SquareTrail trail = square_trail(ctx(), GetParam(), 0.008f, 12.0f, kFrameNs, kFrameS);
    const double expected_lag = trail.speed_px * 0.008 / 2.0;
    ASSERT_GT(expected_lag, 2.5);
    EXPECT_FALSE(has_pass(trail.stats, "motion_history"));  // an exposure within one refresh
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        EXPECT_NEAR(trail.excess[eye] / trail.square_px, 1.0, 0.05) << "eye " << eye;
        EXPECT_NEAR(trail.lag[eye] / expected_lag, 1.0, 0.15) << "eye " << eye;
        std::printf("one frame, eye %u: excess %.2f px (square %.2f), lag %.2f px (speed x exposure / 2: %.2f)\n", eye,
                    trail.excess[eye], trail.square_px, trail.lag[eye], expected_lag);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A slow square's trail is its own even where a fast one passes near (within the tile
// neighbourhood the still pixels take their gather from): a still pixel takes a mover's
// colour only where that mover's own trail reaches it, not the fastest one's.
TEST_P(MotionBlurTest, SlowMoverKeepsItsOwnTrailBesideAFastOne) {
    const SquareTrail trail = square_trail(ctx(), GetParam(), 0.008f, 6.0f, kFrameNs, kFrameS, 16.0f);
    const double expected_lag = trail.speed_px * 0.008 / 2.0;
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        EXPECT_NEAR(trail.excess[eye] / trail.square_px, 1.0, 0.05) << "eye " << eye;
        // Within half a render pixel: the gathers' texels are two pixels wide.
        EXPECT_NEAR(trail.lag[eye], expected_lag, 0.5) << "eye " << eye;
        std::printf("slow beside fast, eye %u: excess %.2f px (square %.2f), lag %.2f px (speed x exposure / 2: %.2f)\n",
                    eye, trail.excess[eye], trail.square_px, trail.lag[eye], expected_lag);
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A long exposure (50 ms, longer than the frame interval) averages recent frames: the same
// square, at constant speed for 4 T (what is older weighs e^-8), leaves a trail whose excess
// light is the square's own (the weights sum to one) and whose centroid lags by speed × T/2
// (a box shutter's mean age) — at 90 Hz and at 45 Hz alike.
TEST_P(MotionBlurTest, LongExposureAveragesRecentFramesAtAnyFrameRate) {
    const float exposure_s = 0.05f;
    double lags[2] = {0.0, 0.0};
    for (int rate : {0, 1}) {
        const int64_t dt_ns = rate == 0 ? kFrameNs : 2 * kFrameNs;
        const SquareTrail trail = square_trail(ctx(), GetParam(), exposure_s, 5.0f, dt_ns, 4 * exposure_s);
        const double expected_lag = trail.speed_px * exposure_s / 2.0;
        ASSERT_GT(expected_lag, 6.0);
        EXPECT_TRUE(has_pass(trail.stats, "motion_history"));
        for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
            EXPECT_NEAR(trail.excess[eye] / trail.square_px, 1.0, 0.05) << "eye " << eye << " at " << 1e9 / dt_ns << " Hz";
            EXPECT_NEAR(trail.lag[eye] / expected_lag, 1.0, 0.12) << "eye " << eye << " at " << 1e9 / dt_ns << " Hz";
            std::printf("long exposure at %.0f Hz, eye %u: excess %.2f px (square %.2f), lag %.2f px (T/2: %.2f)\n",
                        1e9 / dt_ns, eye, trail.excess[eye], trail.square_px, trail.lag[eye], expected_lag);
        }
        lags[rate] = trail.lag[0];
    }
    EXPECT_NEAR(lags[1] / lags[0], 1.0, 0.06) << "45 Hz against 90 Hz";
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A long exposure under a 600°/s head turn without head motion (four frames, −10° to +10°,
// the step edge in view throughout): the still world is not
// averaged (nothing moving was or is there), so every frame is the still frame at its pose.
// An exposure within one refresh has no history at all.
TEST_P(MotionBlurTest, LongExposureLeavesTheStillWorldStillUnderAHeadTurn) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    auto turning = [](double t) { return yawed(-10.0 + 600.0 * t); };  // the edge stays in view
    const int64_t duration_ns = 3 * kFrameNs;
    Scene sharp_scene = step_scene(std::nullopt);
    const HdrFrame sharp = frames_over(ctx(), hmd, sharp_scene, GetParam(), kFrameNs, duration_ns,
                                       [](Scene&, double) {}, turning);
    Scene scene = step_scene(shutter(false, 16, 0.1f));
    const HdrFrame frame = frames_over(ctx(), hmd, scene, GetParam(), kFrameNs, duration_ns, [](Scene&, double) {}, turning);
    EXPECT_TRUE(has_pass(frame.stats, "motion_history"));
    for (uint32_t eye : judged_eyes(ctx(), GetParam()))
        EXPECT_LE(worst_relative_difference(frame.images.hdr[eye], sharp.images.hdr[eye]), 1e-3f) << "eye " << eye;
    Scene short_scene = step_scene(shutter(false));
    EXPECT_FALSE(has_pass(frames_over(ctx(), hmd, short_scene, GetParam(), kFrameNs, kFrameNs, [](Scene&, double) {},
                                      turning).stats,
                          "motion_history"));
    EXPECT_FLOAT_EQ(history_weight(0.05, 0.0), 0.0f);
    EXPECT_FLOAT_EQ(history_weight(0.008, 0.011), 0.0f);
    EXPECT_FLOAT_EQ(history_weight(0.03, 0.01), 0.5f);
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
