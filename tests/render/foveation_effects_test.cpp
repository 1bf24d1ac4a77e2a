// The effects on a foveated frame (docs/rendering.md, "Foveated rendering", "Effects on the
// inset"), lavapipe, validation on: light shafts and ambient obscurance run once on the
// periphery, and the inset's passes read them at its field position. The centre's panel pixels are
// compared with the full-resolution frame of the same scene and effect; the inset must be
// nearer to it than the frame without the effect is, so an inset that ignores it fails.
// The effects' passes shade the periphery's pixels only (the GPU's fragment counts).
#include <algorithm>
#include <cstdio>
#include <functional>
#include <tuple>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <gtest/gtest.h>

#include "render/foveation.hpp"
#include "tests/render/foveation_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

using testing::VulkanTest;

// The lit boxes (red at 1 m, metal at 2.5 m, the floor to 5 m, in the inset's view) and a
// row of bright squares at 4 m: edges at several depths for the blurs to spread. The squares
// are 9 full-resolution pixels across: detail finer than a periphery pixel is aliased before
// any periphery effect blurs it, which no reading of the periphery's result can undo.
Scene effect_scene() {
    Scene scene = testing::lit_boxes_scene();
    for (double x = -1.6; x <= 1.6; x += 0.4)
        testing::add_emissive_square(scene, glm::vec3(x, 0.9, -4.0), 0.2f, glm::vec3(3.0f));
    return scene;
}

const Foveation kSettings{0.5f, 0.5f, 0.1f};
// A render pixel's worth of the inset's extent (as foveation_test.cpp's kMargin).
constexpr double kMargin = 3.0 / 216.0;
// The glare's bounds on glare_scene() (mean |foveated − full| over the centre, share over
// 8/255). Measured 2026-12-17: two-pass mean 1.24 and 1.30/255, 5.2 % and 5.1 % (worst
// 54–56/255) against the glare's own 2.67 and 2.53/255, 7.7 % and 7.0 %; multiview eye 0
// 1.55/255, 5.2 %, of which 0.32/255 is the frame's without glare (multiview's foveated
// plain frame differs from its full one with the sun ahead; two-pass: 0.000). The error is
// resolution, not place: the bright pass thresholds the periphery's half-resolution pixels
// and the glare's texels span 8 full-resolution pixels, so the halos' and the flare discs'
// edges differ (rings; no shift). The bounds leave ~15 % over the measured.
constexpr double kGlareMeanBound = 1.8;
constexpr double kGlareShareBound = 0.065;

// Colour bleeding on the inset (ColourBleedingInTheCentreIsTheFullResolutionOne), the
// change from the cheap indirect: measured 2026-12-17 mean 0.16–0.19/255, 0.26–0.39 % of
// the centre over 8/255, worst 52–54/255 (the plain bilinear read across the box's
// silhouette, as the accessibility's), against the term's own 0.49/255 and 1.7 %.
constexpr double kBleedingMeanBound = 0.3;
constexpr double kBleedingShareBound = 0.008;

// |foveated − full| over the panel pixels that see only the inset (every channel `blend` +
// a pixel inside its border), in 1/255 steps: the largest channel, the mean over RGB, and
// the share of pixels whose RGB mean exceeds 8/255 (where the effects at periphery scale
// differ visibly, at silhouettes).
struct CentreError {
    int worst = 0;
    double mean = 0.0;
    double share_over_8 = 0.0;
    size_t pixels = 0;
};

CentreError centre_error(const HmdProfile& hmd, int eye, const StereoImages& a, const StereoImages& b) {
    CentreError e;
    size_t over = 0;
    for (uint32_t row = 0; row < a.panel_height; ++row)
        for (uint32_t col = 0; col < a.panel_width; ++col) {
            const testing::PanelPlace place = testing::panel_place(hmd, eye, kSettings, col, row);
            if (!place.inside_field || testing::min_edge(place) < kSettings.blend + kMargin) continue;
            const size_t i = size_t(row) * a.panel_width + col;
            ++e.pixels;
            const double d = testing::rgb_difference(a.panel[eye], b.panel[eye], i);
            e.mean += d;
            if (d > 8.0) ++over;
            for (int c = 0; c < 3; ++c)
                e.worst = std::max(e.worst, std::abs(int(a.panel[eye][4 * i + c]) - int(b.panel[eye][4 * i + c])));
        }
    if (e.pixels) {
        e.mean /= double(e.pixels);
        e.share_over_8 = double(over) / double(e.pixels);
    }
    return e;
}

RendererOptions options_for(StereoMode mode, bool foveated, bool counters = false) {
    RendererOptions options;
    options.stereo = mode;
    options.work_counters = counters;
    if (foveated) {
        options.foveation = FoveationChoice::Fixed;
        options.foveation_settings = kSettings;
    }
    return options;
}

using ModeEye = std::tuple<StereoMode, int>;

class FoveationEffects : public VulkanTest, public ::testing::WithParamInterface<ModeEye> {
protected:
    bool skip_eye(StereoMode mode, int eye, std::string& reason) {
        return testing::skip_multiview_right_eye(ctx(), mode, eye, reason);
    }

    // The centre of `foveated` against `full` (the same effect at full resolution) within
    // the bounds, and below 0.6 of `plain` (no effect) against `full`: the effect shows in
    // the centre, so a foveated frame without it there cannot pass.
    void expect_centre(const char* what, int eye, const StereoImages& full, const StereoImages& foveated,
                       const StereoImages& plain, double mean_bound, double share_bound) {
        const HmdProfile hmd = testing::vive_at_two_fifths();
        const CentreError e = centre_error(hmd, eye, foveated, full);
        const CentreError effect = centre_error(hmd, eye, plain, full);
        std::printf("%s eye %d: centre %zu px: foveated - full worst %d/255 mean %.3f/255, %.2f %% over 8/255; "
                    "the effect itself mean %.3f/255, %.2f %% over 8/255\n",
                    what, eye, e.pixels, e.worst, e.mean, 100.0 * e.share_over_8, effect.mean,
                    100.0 * effect.share_over_8);
        EXPECT_GT(e.pixels, 20000u) << what;
        EXPECT_LE(e.mean, mean_bound) << what << ": the inset's effect is not the full-resolution one";
        EXPECT_LE(e.share_over_8, share_bound) << what;
        // An inset that ignores the effect would be `plain` there: as far from `full` as the effect.
        EXPECT_LE(e.mean, 0.6 * effect.mean) << what << ": the inset does not show the effect";
        EXPECT_GT(effect.share_over_8, 0.01) << what << ": the effect barely shows in the centre";
    }
};

// Light shafts: the inset's own shafts_apply (its extinction and phase exact per pixel) with
// the periphery's lit transmittance, at the march's full and half size.
TEST_P(FoveationEffects, LightShaftsInTheCentreAreTheFullResolutionOnes) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    const Scene plain = effect_scene();
    const StereoImages plain_full = testing::render_once(ctx(), hmd, plain, Pose{}, options_for(mode, false));
    for (int divisor : {1, 2}) {
        Scene scene = plain;
        Medium medium;
        medium.sigma_t = 0.15f;
        medium.sigma_s = 0.12f;
        medium.far_m = 30.0f;
        scene.medium = medium;
        ShaftsEffect shafts;
        shafts.divisor = divisor;
        scene.effects.shafts = shafts;
        const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, false));
        const StereoImages fov = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, true));
        testing::save_panels(fov, std::string("foveation_shafts_") + to_string(mode) + "_d" + std::to_string(divisor));
        const std::string what = std::string(to_string(mode)) + " shafts at 1/" + std::to_string(divisor);
        // Measured 2026-12-17 (two-pass left): mean 0.037/255 (1/1) and 0.053/255 (1/2),
        // worst 2/255, no pixel over 8/255: the lit transmittance is smooth across the
        // field and the extinction is the inset's own; the bound leaves ~5x for the other eyes.
        expect_centre(what.c_str(), eye, full, fov, plain_full, 0.25, 0.002);
    }
}

// Ambient obscurance: the inset's forward pass reads the periphery's accessibility,
// resampled bilinearly at its field position (ao_inset, before the inset has a depth).
// The scene gets a brighter sky (the obscurance darkens only the ambient term) and a box
// standing on the floor in the centre, whose contact with the floor is what it darkens.
TEST_P(FoveationEffects, AmbientObscuranceInTheCentreIsTheFullResolutionOne) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene plain = effect_scene();
    plain.environment.constant = glm::vec3(0.9f);
    Material grey;
    grey.base_color_factor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
    grey.roughness_factor = 0.9f;
    testing::add_box(plain, glm::vec3(0.1f, -0.55f, -2.0f), glm::vec3(0.8f), grey);
    const StereoImages plain_full = testing::render_once(ctx(), hmd, plain, Pose{}, options_for(mode, false));
    for (int divisor : {1, 2}) {
        Scene scene = plain;
        AoEffect ao;
        ao.divisor = divisor;
        scene.effects.ao = ao;
        const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, false));
        const StereoImages fov = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, true));
        testing::save_panels(fov, std::string("foveation_ao_") + to_string(mode) + "_d" + std::to_string(divisor));
        const std::string what = std::string(to_string(mode)) + " ao at 1/" + std::to_string(divisor);
        // Measured 2026-12-17 (two-pass left): mean 0.97/255 (1/1) and 1.32/255 (1/2), 2.1 %
        // and 5.2 % of the centre over 8/255, worst 67/255: the plain bilinear read spreads
        // the obscurance across silhouettes by up to a periphery pixel (2 inset pixels), where
        // the full frame's is depth-aware; against the effect's own 2.8–3.0/255.
        expect_centre(what.c_str(), eye, full, fov, plain_full, 1.6, 0.07);
    }
}

// The glare test's scene: the effect scene's bright squares bloom, and the sun ahead (up
// and to the left, over the squares, in the sky) makes the flare, whose ghosts lie on the
// line from it through each eye's centre, so they cross the inset.
Scene glare_scene() {
    Scene scene = effect_scene();
    scene.lights[0].direction = glm::normalize(glm::vec3(0.3f, -0.45f, 1.0f));
    scene.lights[0].intensity = 4.0f;
    return scene;
}

// Bloom and lens flare: computed once on the periphery (at periphery_scale × ¼ size), added
// by the inset's composite at its pixels' field position. Not the full frame's glare to
// within rounding: the bright pass sees the periphery's half-resolution pixels (a square's
// edge pixels are in or out whole) and the glare's texels span twice the angle.
TEST_P(FoveationEffects, GlareInTheCentreIsTheFullResolutionOne) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    const Scene plain = glare_scene();
    Scene scene = plain;
    scene.effects.bloom = BloomEffect{};
    scene.effects.flare = FlareEffect{};
    const StereoImages plain_full = testing::render_once(ctx(), hmd, plain, Pose{}, options_for(mode, false));
    const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, false));
    const StereoImages fov = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, true));
    testing::save_panels(full, std::string("foveation_glare_full_") + to_string(mode));
    testing::save_panels(fov, std::string("foveation_glare_") + to_string(mode));
    const std::string what = std::string(to_string(mode)) + " glare";
    // The bounds: kGlareMeanBound (docs/rendering.md, "Glare on the inset").
    expect_centre(what.c_str(), eye, full, fov, plain_full, kGlareMeanBound, kGlareShareBound);
}

// The camera blurs' frames: frame 1 at `first`, then `between` (moves instances), frame 2
// at `second` a 90 Hz frame later: frame 2's panels. Each renderer gets its own copy of the
// scene (the renderer keeps a reference and `between` moves it).
StereoImages second_frame(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& start, const RendererOptions& options,
                          const Pose& first, const Pose& second, const std::function<void(Scene&)>& between = {}) {
    Scene scene = start;
    StereoRenderer renderer(ctx, hmd, scene, options);
    const int64_t t0 = 1'000'000'000;
    renderer.render(first, t0);
    if (between) between(scene);
    renderer.render(second, t0 + 1'000'000'000 / 90);
    return renderer.read_back();
}

Pose yawed(double degrees) {
    Pose pose;
    pose.orientation = glm::angleAxis(glm::radians(degrees), glm::dvec3(0, 1, 0));
    return pose;
}

// Every instance but the floor (instance 2 of lit_boxes_scene) 0.1 m to the right: the red
// box's front at 0.85 m moves ~23 full-resolution pixels (197 per unit tangent) in the
// 11.1 ms frame, a 17-pixel trail at the 8 ms exposure.
void move_all_but_the_floor(Scene& scene) {
    for (size_t i = 0; i < scene.instances.size(); ++i)
        if (i != 2) scene.instances[i].world = glm::translate(glm::mat4(1.0f), glm::vec3(0.1f, 0, 0)) * scene.instances[i].world;
}

// Depth of field: the half-size gather runs once on the periphery; the inset's composite
// merges it at its field position (depth-aware by depth_inset, the radius in its own
// pixels) and keeps its sharp pixel in focus. The gather drops samples of other depths
// (the digest's rejection), so the squares at 4 m get a dark board 3 cm behind them (one
// surface within 20 %) to blur into; focus on the red box at 1 m: at 4 m σ = D/2 · ¾ =
// 0.0225 in tangent, ~4 full-resolution pixels.
TEST_P(FoveationEffects, DepthOfFieldInTheCentreIsTheFullResolutionOne) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene plain = effect_scene();
    Material board;
    board.base_color_factor = glm::vec4(0.05f, 0.05f, 0.05f, 1.0f);
    testing::add_box(plain, glm::vec3(0.0f, 0.9f, -4.04f), glm::vec3(3.8f, 0.5f, 0.02f), board);
    const StereoImages plain_full = testing::render_once(ctx(), hmd, plain, Pose{}, options_for(mode, false));
    // Measured 2026-12-17 (two-pass both eyes, multiview left), D = 6 cm (σ ≈ 4 px at 4 m):
    // mean 0.46–0.66/255, 1.8–3.0 % of the centre over 8/255, worst 77–173/255, against the
    // effect's own 7.9–8.0/255 and 5.8 %: the gather at periphery_scale × ½ (texels of 4
    // full-resolution pixels) against the full frame's ½ (2 pixels), on squares 9 pixels
    // wide, and the board's silhouette against the sky (the merge's depth test on the
    // periphery's texels). With 32 samples it was 0.98/255 and 3.7 %: half of that was the
    // two sample patterns' own structure at their two resolutions, hence 128 samples here.
    // Not asserted: D = 1.5 cm (σ ≈ 1.1 px), where the periphery's coarser gather shows most:
    // mean 1.03–1.46/255, 3.0–3.2 % against the effect's 2.2/255, 3.2 % (docs/rendering.md,
    // "Depth of field and motion blur on the inset"): too close to the effect to bound.
    Scene scene = plain;
    DofEffect dof;
    dof.focus_m = 1.0f;
    dof.aperture_m = 0.06f;
    dof.samples = 128;
    scene.effects.dof = dof;
    const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, false));
    const StereoImages fov = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode, true));
    testing::save_panels(fov, std::string("foveation_dof_") + to_string(mode));
    expect_centre((std::string(to_string(mode)) + " dof").c_str(), eye, full, fov, plain_full, 1.0, 0.04);
}

// Motion blur: object motion (both head_motion settings: a moving instance blurs with
// either) and a 600°/s head turn with head_motion on. The velocity pass and the gather
// run on the periphery; the inset merges the gather's trail as for depth of field.
TEST_P(FoveationEffects, MotionBlurInTheCentreIsTheFullResolutionOne) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    const Scene plain = effect_scene();
    struct Case {
        const char* what;
        bool head_motion;
        Pose second;
        std::function<void(Scene&)> between;
        double mean_bound, share_bound;
    };
    const double turn = 600.0 / 90.0;  // degrees in a frame
    // Bounds from the measurement of 2026-12-17 (two-pass both eyes, multiview left):
    // object motion mean 1.07–1.17/255, 2.8–3.1 % over 8/255 (the effect itself 2.8–3.0/255,
    // 8.0–8.2 %; before the velocity dilation drew trails on the still world 0.73/255, 2.2 %
    // against the effect's 2.14/255, 6.1 %); the head turn mean 1.59–1.82/255, 4.2–4.6 %
    // (the effect 5.5–5.6/255, 12.5 %). What differs is the trails' ends at silhouettes:
    // the gather's nearest-texel samples on the periphery's half-size texels (4
    // full-resolution pixels) against the full frame's (2), over trails of ~17 full pixels
    // (the box's; the turn's, 6.7° in the frame).
    for (const Case& c : {Case{"object motion", false, Pose{}, move_all_but_the_floor, 1.6, 0.045},
                          Case{"object motion, head_motion on", true, Pose{}, move_all_but_the_floor, 1.6, 0.045},
                          Case{"head turn, head_motion on", true, yawed(turn), {}, 2.5, 0.06}}) {
        Scene scene = plain;
        MotionBlurEffect blur;
        blur.samples = 16;
        blur.head_motion = c.head_motion;
        scene.effects.motion_blur = blur;
        const StereoImages plain_full = second_frame(ctx(), hmd, plain, options_for(mode, false), Pose{}, c.second, c.between);
        const StereoImages full = second_frame(ctx(), hmd, scene, options_for(mode, false), Pose{}, c.second, c.between);
        const StereoImages fov = second_frame(ctx(), hmd, scene, options_for(mode, true), Pose{}, c.second, c.between);
        const std::string what = std::string(to_string(mode)) + " motion blur, " + c.what;
        testing::save_panels(fov, "foveation_motion_" + std::string(to_string(mode)) + "_" +
                                      std::to_string(int(c.head_motion)) + std::to_string(int(c.between != nullptr)));
        expect_centre(what.c_str(), eye, full, fov, plain_full, c.mean_bound, c.share_bound);
    }
}

// By default a head turn does not blur (the comfort setting): foveated or not, frame 2 is
// a still frame at the new pose in the centre.
TEST_P(FoveationEffects, AHeadTurnWithoutHeadMotionLeavesTheCentreSharp) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    const Scene plain = effect_scene();
    Scene scene = plain;
    scene.effects.motion_blur = MotionBlurEffect{};
    const Pose turned = yawed(600.0 / 90.0);
    const StereoImages sharp = second_frame(ctx(), hmd, plain, options_for(mode, true), Pose{}, turned);
    const StereoImages fov = second_frame(ctx(), hmd, scene, options_for(mode, true), Pose{}, turned);
    const CentreError e = centre_error(testing::vive_at_two_fifths(), eye, fov, sharp);
    std::printf("%s head turn without head_motion, eye %d: worst %d/255\n", to_string(mode), eye, e.worst);
    EXPECT_GT(e.pixels, 20000u);
    EXPECT_LE(e.worst, 1);
}

// a − b + 128 per channel: the signed change `b` → `a` as an image (each panel), so the
// centre comparison sees one term of a frame alone.
StereoImages offset_difference(const StereoImages& a, const StereoImages& b) {
    StereoImages d = a;
    for (size_t e = 0; e < 2; ++e)
        for (size_t i = 0; i < d.panel[e].size(); ++i)
            d.panel[e][i] = uint8_t(std::clamp(int(a.panel[e][i]) - int(b.panel[e][i]) + 128, 0, 255));
    return d;
}

// Ambient obscurance's colour bleeding: the periphery's bleeding image (the previous frame's
// forward colour where the test says occluded) resampled at the inset's field position by
// ao_inset with the accessibility's weights. The second of two frames (the first has no
// history), a red box on the floor so that what bleeds onto the floor shows. The term is
// isolated as the change from the "cheap" indirect to "bleeding", foveated against full
// resolution (the accessibility's own inset error, which both indirects share, cancels):
// an inset that ignored the bleeding would show no change where the full frame shows it.
TEST_P(FoveationEffects, ColourBleedingInTheCentreIsTheFullResolutionOne) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene cheap = effect_scene();
    cheap.environment.constant = glm::vec3(0.9f);
    Material red;
    red.base_color_factor = glm::vec4(0.9f, 0.15f, 0.1f, 1.0f);
    red.roughness_factor = 0.9f;
    testing::add_box(cheap, glm::vec3(0.1f, -0.55f, -2.0f), glm::vec3(0.8f), red);
    AoEffect ao;
    ao.indirect = AoIndirect::Cheap;
    cheap.effects.ao = ao;
    Scene bleeding = cheap;
    bleeding.effects.ao->indirect = AoIndirect::Bleeding;
    const auto frame = [&](const Scene& scene, bool foveated) {
        return second_frame(ctx(), hmd, scene, options_for(mode, foveated), Pose{}, Pose{});
    };
    const StereoImages full_cheap = frame(cheap, false), fov_cheap = frame(cheap, true);
    const StereoImages full = frame(bleeding, false), fov = frame(bleeding, true);
    testing::save_panels(fov, std::string("foveation_ao_bleeding_") + to_string(mode));
    StereoImages none = full;  // no change: 128 everywhere
    for (auto& panel : none.panel) std::fill(panel.begin(), panel.end(), uint8_t(128));
    const std::string what = std::string(to_string(mode)) + " ao bleeding, the change from cheap";
    expect_centre(what.c_str(), eye, offset_difference(full, full_cheap), offset_difference(fov, fov_cheap), none,
                  kBleedingMeanBound, kBleedingShareBound);
}

INSTANTIATE_TEST_SUITE_P(BothModesBothEyes, FoveationEffects,
                         ::testing::Combine(::testing::Values(StereoMode::TwoPass, StereoMode::Multiview),
                                            ::testing::Values(0, 1)),
                         [](const ::testing::TestParamInfo<ModeEye>& info) {
                             return std::string(std::get<0>(info.param) == StereoMode::TwoPass ? "TwoPass" : "Multiview") +
                                    (std::get<1>(info.param) == 0 ? "Left" : "Right");
                         });

class FoveationEffectCost : public VulkanTest {};

uint64_t fragments(const FrameStats& stats, const std::string& pass) {
    for (const PassCounters& c : stats.pass_counters)
        if (c.pass == pass) return c.fragment_shader_invocations;
    return 0;
}

// `pass` runs in the full frame (`f`, its statistics) and shades periphery_scale² of its
// fragments in the foveated one (`v`), within `tolerance` of that share.
void expect_periphery_share(StereoMode mode, const char* pass, const FrameStats& f, const FrameStats& v, double tolerance) {
    const double s2 = double(kSettings.periphery_scale) * kSettings.periphery_scale;
    const double ratio = double(fragments(v, pass)) / double(fragments(f, pass));
    std::printf("%s %s: %llu fragments foveated, %llu full (x%.4f; periphery_scale^2 %.4f)\n", to_string(mode), pass,
                static_cast<unsigned long long>(fragments(v, pass)), static_cast<unsigned long long>(fragments(f, pass)),
                ratio, s2);
    EXPECT_GT(fragments(f, pass), 0u) << pass;
    EXPECT_NEAR(ratio, s2, tolerance * s2) << to_string(mode) << " " << pass;
}

// A knob's frame against a renderer built at its settings, bit for bit: the left eye, and
// the right in two-pass (multiview's view 1 is wrong on lavapipe).
void expect_same_panels(StereoMode mode, const StereoImages& a, const StereoImages& b) {
    EXPECT_EQ(testing::max_channel_difference(a.panel[0], b.panel[0]), 0);
    if (mode == StereoMode::TwoPass) {
        EXPECT_EQ(testing::max_channel_difference(a.panel[1], b.panel[1]), 0);
    }
}

// The cost saving: the effects' own passes (the half-size gathers, the march, the
// periphery's shafts_apply, the obscurance's prepass and estimate) shade periphery_scale²
// of the unfoveated frame's fragments; the inset adds only its shafts_apply and its
// obscurance resample over its own pixels (inset² of the frame); the inset composite's
// camera-blur merge only reads, it shades no extra pixel.
TEST_F(FoveationEffectCost, TheEffectsShadeThePeripherysPixelsOnce) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene scene = effect_scene();
    scene.medium = Medium{};
    scene.effects.ao = AoEffect{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        Scene full_scene = scene, fov_scene = scene;
        StereoRenderer full(ctx(), hmd, full_scene, options_for(mode, false, true));
        StereoRenderer fov(ctx(), hmd, fov_scene, options_for(mode, true, true));
        const FrameStats f = full.render(Pose{}), v = fov.render(Pose{});
        for (const char* pass : {"shafts", "shafts_apply", "ao_depth", "ao"}) {
            // A fullscreen pass shades its pixels (+ lavapipe's quads on the diagonal); the
            // depth prepass its triangles' pixels, whose edges weigh more at lower resolution.
            expect_periphery_share(mode, pass, f, v, std::string(pass) == "ao_depth" ? 0.15 : 0.05);
        }
        const uint64_t inset_pixels = uint64_t(fov.inset_regions()[0].width) * fov.inset_regions()[0].height;
        for (const char* pass : {"shafts_apply_inset", "ao_inset"}) {
            const double inset_ratio = double(fragments(v, pass)) / double(2 * inset_pixels);
            std::printf("%s %s: %llu fragments for 2 x %llu pixels (x%.4f)\n", to_string(mode), pass,
                        static_cast<unsigned long long>(fragments(v, pass)),
                        static_cast<unsigned long long>(inset_pixels), inset_ratio);
            EXPECT_GE(inset_ratio, 1.0) << pass;
            EXPECT_LE(inset_ratio, 1.08) << pass;  // lavapipe's quads along the diagonal (foveation_test.cpp)
        }
    }
}

// The governor's knobs on a foveated frame with the effects: the effect knobs (rebuilding
// the periphery's shafts pass, whose image the inset's shafts_apply reads by
// name) and the inset's size (moving the inset passes' field maps) render, from the next
// frame, what a renderer built at those settings renders, byte for byte.
TEST_F(FoveationEffectCost, TheKnobsRenderAsRenderersBuiltAtTheirSettings) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene scene = effect_scene();
    scene.medium = Medium{};
    scene.effects.ao = AoEffect{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer renderer(ctx(), hmd, scene, options_for(mode, true));
        renderer.render(Pose{});
        EffectSamples fewer;
        fewer.shafts_samples = 32;
        renderer.set_effect_samples(fewer);
        renderer.set_inset(0.35f);
        renderer.render(Pose{});
        const StereoImages moved = renderer.read_back();
        Scene built_scene = scene;
        ShaftsEffect shafts;
        shafts.samples = 32;
        built_scene.effects.shafts = shafts;
        RendererOptions options = options_for(mode, true);
        options.foveation_settings->inset = 0.35f;
        const StereoImages built = testing::render_once(ctx(), hmd, built_scene, Pose{}, options);
        expect_same_panels(mode, moved, built);
    }
}

// The glare's cost saving: its four passes run once, on the periphery's ¼-size images, so the
// bloom's shade periphery_scale² of the unfoveated frame's fragments and the flare's fewer,
// and no glare pass runs for the inset.
TEST_F(FoveationEffectCost, TheGlareShadesThePeripherysPixelsOnce) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene scene = glare_scene();
    scene.effects.bloom = BloomEffect{};
    scene.effects.flare = FlareEffect{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        StereoRenderer full(ctx(), hmd, scene, options_for(mode, false, true));
        StereoRenderer fov(ctx(), hmd, scene, options_for(mode, true, true));
        const FrameStats f = full.render(Pose{}), v = fov.render(Pose{});
        // The ¼-size images' rounded-up last rows and columns, lavapipe's quads on the diagonal.
        for (const char* pass : {"bloom_bright", "bloom_blur_x", "bloom_blur_y"}) expect_periphery_share(mode, pass, f, v, 0.1);
        // The flare's sprites are a few ¼-size texels across, so whole 2×2 quads along their
        // edges weigh more at the lower resolution (measured: 720 of 1 312 fragments, ×0.55):
        // fewer, not periphery_scale² of them.
        std::printf("%s flare: %llu fragments foveated, %llu full\n", to_string(mode),
                    static_cast<unsigned long long>(fragments(v, "flare")),
                    static_cast<unsigned long long>(fragments(f, "flare")));
        EXPECT_GT(fragments(v, "flare"), 0u);
        EXPECT_LT(fragments(v, "flare"), fragments(f, "flare"));
        const std::vector<std::string> names = fov.pass_names();
        EXPECT_EQ(std::count_if(names.begin(), names.end(),
                                [](const std::string& n) { return n.find("bloom") == 0 || n.find("flare") == 0; }),
                  4);
    }
}

// The knobs with the glare: bloom's taps (rebuilding the periphery's blurs), the inset's
// size (moving composite_inset's field map) and the periphery's scale (the glare's rendered
// part) render, from the next frame, what a renderer built at those settings renders.
TEST_F(FoveationEffectCost, TheKnobsWithTheGlareRenderAsRenderersBuiltAtTheirSettings) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene scene = glare_scene();
    scene.effects.bloom = BloomEffect{};
    scene.effects.flare = FlareEffect{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer renderer(ctx(), hmd, scene, options_for(mode, true));
        renderer.render(Pose{});
        EffectSamples fewer;
        fewer.bloom_taps = 5;
        renderer.set_effect_samples(fewer);
        renderer.set_inset(0.35f);
        renderer.set_periphery_scale(0.7f);
        renderer.render(Pose{});
        const StereoImages moved = renderer.read_back();
        Scene built_scene = scene;
        built_scene.effects.bloom->taps = 5;
        RendererOptions options = options_for(mode, true);
        options.foveation_settings->inset = 0.35f;
        options.foveation_settings->periphery_scale = 0.7f;
        const StereoImages built = testing::render_once(ctx(), hmd, built_scene, Pose{}, options);
        expect_same_panels(mode, moved, built);
    }
}

// Depth of field and motion blur on a foveated frame: their half-size gathers shade
// periphery_scale² of the unfoveated frame's fragments, and the inset adds no pass (its
// composite merges the gathers' image; composite_inset shades its own pixels as without them).
TEST_F(FoveationEffectCost, TheCameraBlursShadeThePeripherysPixelsOnce) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene scene = effect_scene();
    scene.effects.dof = DofEffect{};
    scene.effects.motion_blur = MotionBlurEffect{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        StereoRenderer full(ctx(), hmd, scene, options_for(mode, false, true));
        StereoRenderer fov(ctx(), hmd, scene, options_for(mode, true, true));
        const FrameStats f = full.render(Pose{}), v = fov.render(Pose{});
        for (const char* pass : {"dof", "motion_blur"}) expect_periphery_share(mode, pass, f, v, 0.08);  // quads on the diagonal
        const uint64_t inset_pixels = uint64_t(fov.inset_regions()[0].width) * fov.inset_regions()[0].height;
        const double inset_ratio = double(fragments(v, "composite_inset")) / double(2 * inset_pixels);
        EXPECT_GE(inset_ratio, 1.0);
        EXPECT_LE(inset_ratio, 1.08);
        const std::vector<std::string> names = fov.pass_names();
        for (const char* pass : {"dof", "velocity", "motion_blur", "composite_inset"})
            EXPECT_NE(std::find(names.begin(), names.end(), pass), names.end()) << pass;
    }
}

// The effect knobs (the gathers' sample counts: the periphery's passes rebuilt, the inset's
// composite reads their image by name) and the inset's size (its composite's field map and
// size) with the camera blurs: from the next frame what a renderer built at those settings
// renders, byte for byte, with an object moving between the frames.
TEST_F(FoveationEffectCost, TheCameraBlurKnobsRenderAsRenderersBuiltAtTheirSettings) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    Scene start = effect_scene();
    DofEffect dof;
    dof.focus_m = 1.0f;
    dof.aperture_m = 0.03f;
    start.effects.dof = dof;
    start.effects.motion_blur = MotionBlurEffect{};
    const int64_t t0 = 1'000'000'000, frame = 1'000'000'000 / 90;
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        Scene scene = start;
        StereoRenderer renderer(ctx(), hmd, scene, options_for(mode, true));
        renderer.render(Pose{}, t0);
        EffectSamples fewer;
        fewer.dof_samples = 8;
        fewer.motion_blur_samples = 4;
        renderer.set_effect_samples(fewer);
        renderer.set_inset(0.35f);
        renderer.render(Pose{}, t0 + frame);
        move_all_but_the_floor(scene);
        renderer.render(Pose{}, t0 + 2 * frame);
        const StereoImages changed = renderer.read_back();
        Scene built_start = start;
        built_start.effects.dof->samples = 8;
        built_start.effects.motion_blur->samples = 4;
        RendererOptions options = options_for(mode, true);
        options.foveation_settings->inset = 0.35f;
        const StereoImages built = second_frame(ctx(), hmd, built_start, options, Pose{}, Pose{}, move_all_but_the_floor);
        expect_same_panels(mode, changed, built);
    }
}

}  // namespace
}  // namespace parallax
