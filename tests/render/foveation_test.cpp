// Fixed foveated rendering by an inset (render/foveation.*, the inset passes of
// render/stereo_renderer.cpp, shaders/lens_mesh.*) on lavapipe, validation on: foveation
// off is the unfoveated frame byte for byte; the centre's panel pixels equal the
// full-resolution frame's; across the seam the error ramps as the stated linear blend
// allows; the shaded-pixel counts are the configured regions' (and the GPU's own count of
// the composite's fragments). Both eyes, both stereo modes. Which panel pixels lie in the
// inset, the seam band or the periphery is computed here from the lens formula, apart from
// the renderer, so a wrong inset position cannot agree with itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "render/foveation.hpp"
#include "runtime/foveation_knobs.hpp"
#include "tests/render/foveation_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

using testing::VulkanTest;
using testing::min_edge;
using testing::max_edge;
using testing::panel_place;
using testing::PanelPlace;
using testing::rgb_difference;
using testing::Tangents;

HmdProfile test_headset() { return testing::vive_at_two_fifths(); }

// The lit boxes (shadowed sun, constant environment) plus a grid of small bright squares
// of about 2 render pixels across the seams: fine detail the half-resolution periphery
// cannot hold, so the periphery differs from the full-resolution frame where it shows.
Scene detailed_scene() {
    Scene scene = testing::lit_boxes_scene();
    for (double y = -0.45; y <= 0.45; y += 0.03)
        for (double x = -1.0; x <= 1.0; x += 0.03)
            testing::add_emissive_square(scene, glm::vec3(4.0 * x, 4.0 * y, -4.0), 0.05f, glm::vec3(3.0f));
    return scene;
}

using testing::foveated;
using testing::options_for;

using ModeEye = std::tuple<StereoMode, int>;

class FoveationRender : public VulkanTest, public ::testing::WithParamInterface<ModeEye> {
protected:
    bool skip_eye(StereoMode mode, int eye, std::string& reason) {
        return testing::skip_multiview_right_eye(ctx(), mode, eye, reason);
    }
};

// A render pixel's worth of the inset's extent, beyond which the lens mesh's approximation
// of the formula (well under a pixel, lens_mesh.hpp) cannot move a pixel across a region.
constexpr double kMargin = 3.0 / 216.0;

TEST_P(FoveationRender, CentreEqualsTheFullResolutionFrameAndThePeripheryDoesNot) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    const Foveation settings{0.5f, 0.5f, 0.1f};
    const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode));
    const StereoImages fov = testing::render_once(ctx(), hmd, scene, Pose{}, foveated(mode, settings));
    testing::save_panels(fov, std::string("foveation_") + to_string(mode));
    ASSERT_EQ(full.panel[eye].size(), fov.panel[eye].size());
    int centre_worst = 0;
    double periphery_worst = 0.0;
    size_t centre_pixels = 0, periphery_pixels = 0;
    for (uint32_t row = 0; row < full.panel_height; ++row)
        for (uint32_t col = 0; col < full.panel_width; ++col) {
            const PanelPlace place = panel_place(hmd, eye, settings, col, row);
            if (!place.inside_field) continue;
            const size_t i = size_t(row) * full.panel_width + col;
            if (min_edge(place) >= settings.blend + kMargin) {
                ++centre_pixels;
                for (int c = 0; c < 3; ++c)
                    centre_worst = std::max(centre_worst, std::abs(int(full.panel[eye][4 * i + c]) - int(fov.panel[eye][4 * i + c])));
            } else if (max_edge(place) < -kMargin) {
                ++periphery_pixels;
                periphery_worst = std::max(periphery_worst, rgb_difference(full.panel[eye], fov.panel[eye], i));
            }
        }
    std::printf("%s eye %d: centre %zu px worst %d/255, periphery %zu px worst %.1f/255\n", to_string(mode), eye,
                centre_pixels, centre_worst, periphery_pixels, periphery_worst);
    EXPECT_GT(centre_pixels, 20000u);
    EXPECT_LE(centre_worst, 1) << "the inset's pixels are not the full-resolution frame's";
    // The measurement means something only if the periphery really is at half resolution.
    EXPECT_GT(periphery_pixels, 20000u);
    EXPECT_GT(periphery_worst, 32.0) << "the periphery looks like the full-resolution frame";
}

// Across the seam the foveated frame B moves from the periphery P (the frame at the
// periphery's scale) to the full-resolution F. With the blend weight w rising linearly
// from 0 at the inset's border to 1 at `blend` inside, B − F = (1 − w)(P − F): measured
// in bands of the distance to the border, the mean |B − F| of each band is (1 − w) times
// its mean |P − F|, and the step between neighbouring bands no larger than that ramp's.
// A hard seam (or a blend narrower than stated) jumps by all of |P − F| in one band.
TEST_P(FoveationRender, SeamRampsAsTheBlendAllows) {
    const auto [mode, eye] = GetParam();
    if (std::string why; skip_eye(mode, eye, why)) GTEST_SKIP() << why;
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    const Foveation settings{0.5f, 0.5f, 0.2f};
    RendererOptions periphery_only = options_for(mode);
    periphery_only.resolution_scale = settings.periphery_scale;
    const StereoImages full = testing::render_once(ctx(), hmd, scene, Pose{}, options_for(mode));
    const StereoImages periphery = testing::render_once(ctx(), hmd, scene, Pose{}, periphery_only);
    const StereoImages blended = testing::render_once(ctx(), hmd, scene, Pose{}, foveated(mode, settings));
    // Bands of blend/8 from 2 bands outside the border to 2 beyond the blend.
    constexpr int kBands = 12;
    const double band = settings.blend / 8.0, first = -2.0 * band;
    struct Band {
        double blended_error = 0.0, periphery_error = 0.0, weight = 0.0;
        size_t pixels = 0;
    };
    std::vector<Band> bands(kBands);
    for (uint32_t row = 0; row < full.panel_height; ++row)
        for (uint32_t col = 0; col < full.panel_width; ++col) {
            const PanelPlace place = panel_place(hmd, eye, settings, col, row);
            if (!place.inside_field) continue;
            const int b = int(std::floor((place.edge[1] - first) / band));
            if (b < 0 || b >= kBands) continue;
            const size_t i = size_t(row) * full.panel_width + col;
            bands[b].blended_error += rgb_difference(blended.panel[eye], full.panel[eye], i);
            bands[b].periphery_error += rgb_difference(periphery.panel[eye], full.panel[eye], i);
            bands[b].weight += std::clamp(place.edge[1] / settings.blend, 0.0, 1.0);
            ++bands[b].pixels;
        }
    std::vector<double> measured, expected;
    for (int b = 0; b < kBands; ++b) {
        Band& s = bands[b];
        ASSERT_GT(s.pixels, 500u) << "band " << b;
        s.blended_error /= s.pixels;
        s.periphery_error /= s.pixels;
        s.weight /= s.pixels;
        measured.push_back(s.blended_error);
        expected.push_back((1.0 - s.weight) * s.periphery_error);
        std::printf("%s eye %d band %2d (edge %+.3f): w %.3f  |B-F| %.3f  (1-w)|P-F| %.3f  |P-F| %.3f  (%zu px)\n",
                    to_string(mode), eye, b, first + (b + 0.5) * band, s.weight, measured.back(), expected.back(),
                    s.periphery_error, s.pixels);
        // 8-bit rounding of both images, and the mesh's fraction of a pixel.
        EXPECT_NEAR(measured.back(), expected.back(), 0.5 + 0.15 * s.periphery_error) << "band " << b;
    }
    EXPECT_GT(bands[0].periphery_error, 2.0) << "no detail at the seam to measure it on";
    double step = 0.0, allowed = 0.0;
    for (int b = 0; b + 1 < kBands; ++b) {
        step = std::max(step, std::abs(measured[b + 1] - measured[b]));
        allowed = std::max(allowed, std::abs(expected[b + 1] - expected[b]));
    }
    std::printf("%s eye %d: largest step between bands %.3f/255, the blend allows %.3f/255, a hard seam %.3f/255\n",
                to_string(mode), eye, step, allowed, bands[1].periphery_error);
    EXPECT_LE(step, allowed + 0.5);
    EXPECT_LT(step, 0.5 * bands[1].periphery_error) << "the seam is as hard as no blend";
}

INSTANTIATE_TEST_SUITE_P(BothModesBothEyes, FoveationRender,
                         ::testing::Combine(::testing::Values(StereoMode::TwoPass, StereoMode::Multiview),
                                            ::testing::Values(0, 1)),
                         [](const ::testing::TestParamInfo<ModeEye>& info) {
                             return std::string(std::get<0>(info.param) == StereoMode::TwoPass ? "TwoPass" : "Multiview") +
                                    (std::get<1>(info.param) == 0 ? "Left" : "Right");
                         });

class FoveationFrame : public VulkanTest {};

// `--foveation off` with a scene that asks for it renders exactly the scene without it:
// the same passes, the same bytes, in both modes.
TEST_F(FoveationFrame, OffIsTheUnfoveatedFrameByteForByte) {
    const HmdProfile hmd = test_headset();
    const Scene plain = detailed_scene();
    Scene asking = plain;
    asking.foveation = Foveation{0.4f, 0.5f, 0.1f};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        RendererOptions off = options_for(mode);
        off.foveation = FoveationChoice::Off;
        StereoRenderer a(ctx(), hmd, plain, options_for(mode));
        StereoRenderer b(ctx(), hmd, asking, off);
        a.render(Pose{});
        b.render(Pose{});
        EXPECT_EQ(a.pass_names(), b.pass_names());
        const StereoImages ia = a.read_back(), ib = b.read_back();
        for (int e = 0; e < 2; ++e) EXPECT_TRUE(ia.panel[e] == ib.panel[e]) << to_string(mode) << " eye " << e;
        // The scene's block (FoveationChoice::Scene) does turn it on.
        StereoRenderer c(ctx(), hmd, asking, options_for(mode));
        const auto names = c.pass_names();
        EXPECT_NE(std::find(names.begin(), names.end(), "forward_inset"), names.end());
        EXPECT_NE(std::find(names.begin(), names.end(), "composite_inset"), names.end());
        EXPECT_FALSE(b.foveation().has_value());
        EXPECT_EQ(b.shaded_pixels(0).centre, 0u);
    }
}

// The report's counts are the configured regions: the periphery round(size × scale), the
// inset round(size × inset), per eye; and the GPU's own count of fragments the composites
// shaded (one per pixel, both eyes, plus lavapipe's quad overhead) agrees with them.
TEST_F(FoveationFrame, ShadedPixelsAreTheConfiguredRegions) {
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        RendererOptions options = foveated(mode, Foveation{0.4f, 0.6f, 0.1f});
        options.work_counters = true;
        StereoRenderer renderer(ctx(), hmd, scene, options);
        const FrameStats stats = renderer.render(Pose{});
        const uint64_t periphery = uint64_t(std::lround(432 * 0.6)) * uint64_t(std::lround(480 * 0.6));
        const uint64_t centre = uint64_t(std::lround(432 * 0.4)) * uint64_t(std::lround(480 * 0.4));
        for (int e = 0; e < 2; ++e) {
            EXPECT_EQ(renderer.shaded_pixels(e).periphery, periphery) << to_string(mode);
            EXPECT_EQ(renderer.shaded_pixels(e).centre, centre) << to_string(mode);
            const InsetRegion& r = renderer.inset_regions()[size_t(e)];
            // The lens axis (tangent 0) lies inside the inset.
            const Tangents tan(hmd.fov[e]);
            const double axis_col = -tan.left / (tan.right - tan.left) * 432.0;
            const double axis_row = tan.up / (tan.up - tan.down) * 480.0;
            EXPECT_LE(r.x, axis_col);
            EXPECT_GE(r.x + r.width, axis_col);
            EXPECT_LE(r.y, axis_row);
            EXPECT_GE(r.y + r.height, axis_row);
        }
            // lavapipe shades whole quads along the quad's diagonal and the viewport's odd edges:
        // a few per cent above one fragment per pixel, never below.
        const auto expect_fragments = [&](const PassCounters& counters, uint64_t pixels) {
            const double ratio = double(counters.fragment_shader_invocations) / double(2 * pixels);
            std::printf("%s %s: %llu fragments for 2 x %llu pixels (x%.4f)\n", to_string(mode), counters.pass.c_str(),
                        static_cast<unsigned long long>(counters.fragment_shader_invocations),
                        static_cast<unsigned long long>(pixels), ratio);
            EXPECT_GE(ratio, 1.0) << counters.pass;
            EXPECT_LE(ratio, 1.08) << counters.pass;
        };
        int found = 0;
        for (const PassCounters& counters : stats.pass_counters) {
            if (counters.pass == "composite") expect_fragments(counters, periphery), ++found;
            if (counters.pass == "composite_inset") expect_fragments(counters, centre), ++found;
        }
        EXPECT_EQ(found, 2);
    }
}

// The inset's forward pass draws only what its sub-frustum sees: on the detailed scene
// (squares across the whole field, most outside the inset) it draws fewer instances than
// the frame's list, and its frame is the one that draws the whole list into the inset.
TEST_F(FoveationFrame, InsetDrawsOnlyWhatItsFrustumSees) {
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    const Pose turned{glm::dvec3(0.0, 0.0, 0.0), glm::angleAxis(0.2, glm::normalize(glm::dvec3(0.3, 1.0, 0.0)))};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview})
        for (const Pose& head : {Pose{}, turned}) {
            RendererOptions unculled = foveated(mode, Foveation{0.4f, 0.5f, 0.1f});
            unculled.inset_cull = false;
            StereoRenderer a(ctx(), hmd, scene, foveated(mode, Foveation{0.4f, 0.5f, 0.1f}));
            StereoRenderer b(ctx(), hmd, scene, unculled);
            const FrameStats culled_stats = a.render(head), unculled_stats = b.render(head);
            const StereoImages culled = a.read_back(), whole = b.read_back();
            for (int e = 0; e < 2; ++e) {
                std::printf("%s eye %d: the inset draws %u of the frame's %u instances\n", to_string(mode), e,
                            culled_stats.inset_draws[e], culled_stats.draws);
                EXPECT_EQ(unculled_stats.inset_draws[e], unculled_stats.draws);
                EXPECT_GT(culled_stats.inset_draws[e], 0u);
                EXPECT_LT(culled_stats.inset_draws[e], culled_stats.draws / 2) << to_string(mode) << " eye " << e;
                EXPECT_LE(testing::max_channel_difference(culled.panel[e], whole.panel[e]), 1)
                    << to_string(mode) << " eye " << e << ": culling changed the inset's pixels";
            }
            // Two-pass culls each eye to its own inset; multiview one list for both.
            if (mode == StereoMode::Multiview) {
                EXPECT_EQ(culled_stats.inset_draws[0], culled_stats.inset_draws[1]);
            }
        }
}

// The lens mesh draws each triangle with its region's variant (periphery only, blend band,
// inset only) and its frame is the one the blend shader draws on every triangle: with no
// timewarp, with one inside the regions' tolerance (their margin holds) and with one
// beyond it (every triangle blends again). The band is a minority of the triangles.
TEST_F(FoveationFrame, SplitLensMeshIsTheBlendEverywhere) {
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    const Foveation settings{0.5f, 0.5f, 0.1f};
    const auto warped = [](double degrees) {
        return Pose{glm::dvec3(0.0), glm::angleAxis(glm::radians(degrees), glm::normalize(glm::dvec3(1.0, 1.0, 0.3)))};
    };
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        RendererOptions unsplit = foveated(mode, settings);
        unsplit.lens_mesh_split = false;
        StereoRenderer a(ctx(), hmd, scene, foveated(mode, settings));
        StereoRenderer b(ctx(), hmd, scene, unsplit);
        const auto regions = a.lens_region_triangles();
        ASSERT_TRUE(regions.has_value());
        const uint32_t total = (*regions)[0] + (*regions)[1] + (*regions)[2];
        std::printf("%s: lens-mesh triangles periphery %u, band %u, inset %u\n", to_string(mode), (*regions)[0],
                    (*regions)[1], (*regions)[2]);
        EXPECT_GT((*regions)[size_t(LensRegion::Periphery)], total / 4);
        EXPECT_GT((*regions)[size_t(LensRegion::Inset)], total / 20);
        EXPECT_LT((*regions)[size_t(LensRegion::Band)], total / 2);
        EXPECT_EQ(b.lens_region_triangles()->at(size_t(LensRegion::Band)), total);
        for (double degrees : {0.0, 1.9, 6.0}) {
            for (StereoRenderer* r : {&a, &b}) {
                r->render_scene(Pose{});
                r->composite(warped(degrees));
            }
            const StereoImages split = a.read_back(), blended = b.read_back();
            for (int e = 0; e < 2; ++e)
                EXPECT_LE(testing::max_channel_difference(split.panel[e], blended.panel[e]), 1)
                    << to_string(mode) << " eye " << e << ", timewarp " << degrees << " degrees";
        }
    }
}

// The governor's foveation knobs (runtime/foveation_knobs.hpp): their levels are the start
// and the tradeoff grid's points below it; every pair of levels renders, from the next
// frame on, what a renderer built with that setting renders, byte for byte, both modes.
TEST_F(FoveationFrame, TheFoveationKnobsRenderAsRenderersBuiltAtTheirLevels) {
    const HmdProfile hmd = test_headset();
    const Scene scene = detailed_scene();
    const Foveation start{0.5f, 0.7f, 0.1f};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        std::vector<int> eyes{0};
        if (mode == StereoMode::TwoPass || !testing::multiview_view1_skip_reason(ctx())) eyes.push_back(1);
        StereoRenderer renderer(ctx(), hmd, scene, foveated(mode, start));
        renderer.render(Pose{});
        PeripheryScaleKnob periphery(renderer);
        InsetKnob inset(renderer);
        ASSERT_EQ(periphery.level_count(), 3);
        ASSERT_EQ(inset.level_count(), 2);
        EXPECT_FLOAT_EQ(periphery.scale(2), 0.35f);
        EXPECT_FLOAT_EQ(inset.inset(1), 0.35f);
        for (int p : {1, 2, 0})
            for (int i : {1, 0}) {
                periphery.set_level(p);
                inset.set_level(i);
                renderer.render(Pose{});
                EXPECT_FLOAT_EQ(renderer.foveation()->periphery_scale, periphery.scale(p));
                EXPECT_FLOAT_EQ(renderer.foveation()->inset, inset.inset(i));
                const StereoImages moved = renderer.read_back();
                const StereoImages built = testing::render_once(
                    ctx(), hmd, scene, Pose{}, foveated(mode, Foveation{inset.inset(i), periphery.scale(p), start.blend}));
                for (int e : eyes)
                    EXPECT_EQ(testing::max_channel_difference(moved.panel[e], built.panel[e]), 0)
                        << "periphery " << periphery.scale(p) << ", inset " << inset.inset(i) << ", eye " << e;
            }
        // Applied at the next frame, not before.
        periphery.set_level(2);
        EXPECT_FLOAT_EQ(renderer.foveation()->periphery_scale, start.periphery_scale);
    }
}

// The knobs' errors: from the tradeoff grid when the start lies on it, 0 at the start and
// above it below (the periphery's at the start inset, the inset's at the start periphery;
// what a level adds, sqrt(E² − E_start²)); none off the grid.
TEST(FoveationKnobs, ErrorsComeFromTheGridAndGrowDownTheLevels) {
    const std::vector<double> periphery = foveation_level_errors({0.7f, 0.5f, 0.35f}, true, 0.5f);
    const std::vector<double> inset = foveation_level_errors({0.65f, 0.5f, 0.35f}, false, 0.7f);
    for (const auto& errors : {periphery, inset}) {
        ASSERT_EQ(errors.size(), 3u);
        EXPECT_EQ(errors[0], 0.0);
        EXPECT_GT(errors[1], 0.0);
        EXPECT_GT(errors[2], 0.0);
    }
    // The inset's errors grow as it shrinks (the measured grid at periphery 0.7).
    EXPECT_GT(inset[2], inset[1]);
    const double e0 = FoveationGrid::rmse()[1][0], e1 = FoveationGrid::rmse()[1][1];
    EXPECT_DOUBLE_EQ(periphery[1], std::sqrt(e1 * e1 - e0 * e0));
    EXPECT_TRUE(foveation_level_errors({0.6f, 0.5f}, true, 0.5f).empty());
    EXPECT_TRUE(foveation_level_errors({0.7f, 0.5f}, true, 0.45f).empty());
    EXPECT_EQ(foveation_levels(FoveationGrid::kPeripheries, 0.6f), (std::vector<float>{0.6f, 0.5f, 0.35f}));
    EXPECT_LT(FoveationGrid::periphery_step_cost(), 1.0);
    EXPECT_LT(FoveationGrid::inset_step_cost(), 1.0);
}

TEST_F(FoveationFrame, RefusesWhatTheInsetCannotRun) {
    const HmdProfile hmd = test_headset();
    Scene scene = detailed_scene();
    RendererOptions per_pixel = foveated(StereoMode::TwoPass, Foveation{});
    per_pixel.distortion_path = DistortionPath::PerPixel;
    EXPECT_THROW(StereoRenderer(ctx(), hmd, scene, per_pixel), InputError);
}

}  // namespace
}  // namespace parallax
