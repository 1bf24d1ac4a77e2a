// FXAA and MSAA on a foveated frame (render/stereo_renderer.cpp: add_inset_post_filter, the
// graph's multisampled twins of the inset's images; docs/rendering.md, "Anti-aliasing on the
// inset"), lavapipe, validation on. The centre's panel pixels (every channel blend + a
// margin inside the inset, placed by the lens formula in foveation_testing.hpp) equal the
// full-resolution frame's of the same scene and filter within 1/255: both run at full
// resolution on the inset. Each test also shows the filter is visible in the centre, so an
// inset that skips it cannot pass; and the knobs render what a renderer built at their
// level renders.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/render/foveation_testing.hpp"
#include "tests/render/glare_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

constexpr StereoMode kModes[] = {StereoMode::TwoPass, StereoMode::Multiview};

using testing::foveated;
using testing::options_for;

// A render pixel's worth of the inset's extent (216 pixels wide here), beyond which the lens
// mesh's approximation of the formula cannot move a pixel across a region.
constexpr double kInsetMargin = 3.0 / 216.0;

// |a − b| over the panel pixels of `eye` whose every channel lies `blend` + kInsetMargin
// inside the inset (where the foveated frame shows the inset alone; foveation_testing.hpp
// places them by the lens formula): how many, the largest channel difference and the mean
// over RGB, in 1/255 steps.
struct CentreDifference {
    size_t pixels = 0;
    int worst = 0;
    double mean = 0.0;
};

CentreDifference centre_difference(const HmdProfile& hmd, int eye, const Foveation& settings, const StereoImages& a,
                                   const StereoImages& b) {
    CentreDifference d;
    if (a.panel[eye].size() != b.panel[eye].size()) return {0, 255, 255.0};
    for (uint32_t row = 0; row < a.panel_height; ++row)
        for (uint32_t col = 0; col < a.panel_width; ++col) {
            const testing::PanelPlace place = testing::panel_place(hmd, eye, settings, col, row);
            if (!place.inside_field || testing::min_edge(place) < settings.blend + kInsetMargin) continue;
            const size_t i = size_t(row) * a.panel_width + col;
            ++d.pixels;
            d.mean += testing::rgb_difference(a.panel[eye], b.panel[eye], i);
            for (int c = 0; c < 3; ++c)
                d.worst = std::max(d.worst, std::abs(int(a.panel[eye][4 * i + c]) - int(b.panel[eye][4 * i + c])));
        }
    if (d.pixels) d.mean /= double(d.pixels);
    return d;
}

class FoveatedEffects : public testing::VulkanTest {
protected:
    // The centre of `fov` against `full`, both eyes this device judges in `mode`, printed.
    std::vector<CentreDifference> centre(StereoMode mode, const Foveation& settings, const StereoImages& fov,
                                         const StereoImages& full, const char* what) {
        std::vector<CentreDifference> out;
        for (uint32_t eye : testing::judged_eyes(ctx(), mode)) {
            out.push_back(centre_difference(hmd_, int(eye), settings, fov, full));
            std::printf("%s %s eye %u: %zu centre px, worst %d/255, mean %.3f/255\n", to_string(mode), what, eye,
                        out.back().pixels, out.back().worst, out.back().mean);
        }
        return out;
    }

    const HmdProfile hmd_ = testing::vive_at_two_fifths();
};

// The lit boxes: their silhouettes in the centre are the edges FXAA and MSAA smooth.
Scene fxaa_scene(bool fxaa) {
    Scene scene = testing::lit_boxes_scene();
    scene.antialiasing.post = fxaa ? PostFilter::Fxaa : PostFilter::None;
    return scene;
}

// The centre's judged pixels: the foveated frame within 1/255 of the full-resolution one,
// where the effect itself moves them by far more (so an inset without it fails).
template <typename Errors>
void expect_centre_matches(const Errors& foveated_error, const Errors& effect_itself, StereoMode mode,
                           const char* effect) {
    for (size_t k = 0; k < foveated_error.size(); ++k) {
        EXPECT_GT(foveated_error[k].pixels, 20000u);
        EXPECT_LE(foveated_error[k].worst, 1) << effect << " " << to_string(mode) << " eye " << k;
        EXPECT_GT(effect_itself[k].worst, 16) << effect << " does nothing visible in the centre";
    }
}

// FXAA runs on the inset at full resolution (its own instance): the centre is the
// full-resolution filtered frame's within 1/255, and the filter changes the centre by far
// more than that, so an inset left unfiltered fails.
TEST_F(FoveatedEffects, FxaaCentreEqualsTheFullResolutionFilteredFrame) {
    const Foveation settings{0.5f, 0.5f, 0.1f};
    const Scene with = fxaa_scene(true), without = fxaa_scene(false);
    for (StereoMode mode : kModes) {
        const StereoImages full = testing::render_once(ctx(), hmd_, with, Pose{}, options_for(mode));
        const StereoImages plain = testing::render_once(ctx(), hmd_, without, Pose{}, options_for(mode));
        const StereoImages fov = testing::render_once(ctx(), hmd_, with, Pose{}, foveated(mode, settings));
        const auto foveated_error = centre(mode, settings, fov, full, "fxaa foveated vs full");
        const auto filter_itself = centre(mode, settings, plain, full, "no fxaa vs fxaa (full)");
        expect_centre_matches(foveated_error, filter_itself, mode, "FXAA");
    }
}

// The governor's FXAA knob (set_post_filter) and the inset knob with FXAA on: each frame is
// the one a renderer built at that setting renders, byte for byte.
TEST_F(FoveatedEffects, FxaaKnobAndInsetKnobRenderAsBuilt) {
    const Foveation start{0.5f, 0.5f, 0.1f};
    const Scene with = fxaa_scene(true), without = fxaa_scene(false);
    for (StereoMode mode : kModes) {
        StereoRenderer renderer(ctx(), hmd_, with, foveated(mode, start));
        renderer.render(Pose{});
        const auto expect_as_built = [&](const Scene& scene, const Foveation& settings, const char* what) {
            renderer.render(Pose{});
            const StereoImages moved = renderer.read_back();
            const StereoImages built = testing::render_once(ctx(), hmd_, scene, Pose{}, foveated(mode, settings));
            for (uint32_t eye : testing::judged_eyes(ctx(), mode))
                EXPECT_EQ(testing::max_channel_difference(moved.panel[eye], built.panel[eye]), 0)
                    << to_string(mode) << " eye " << eye << ": " << what;
        };
        renderer.set_post_filter(PostFilter::None);
        expect_as_built(without, start, "FXAA turned off");
        renderer.set_post_filter(PostFilter::Fxaa);
        expect_as_built(with, start, "FXAA turned on again");
        renderer.set_inset(0.35f);
        expect_as_built(with, Foveation{0.35f, 0.5f, 0.1f}, "inset 0.35 with FXAA");
    }
}

// The largest MSAA count the device renders (lavapipe: 4), 1 when it has none above 1.
uint32_t most_samples(vk::VulkanContext& ctx) { return supported_sample_counts(ctx).back(); }

// MSAA: the inset's forward pass renders into the graph's multisampled twins of its images
// and resolves them, at full resolution: the centre is the full-resolution multisampled
// frame's within 1/255, and MSAA changes the centre by far more, so a single-sampled inset fails.
TEST_F(FoveatedEffects, MsaaCentreEqualsTheFullResolutionMultisampledFrame) {
    const uint32_t samples = most_samples(ctx());
    if (samples < 2) GTEST_SKIP() << "device '" << ctx().device_name() << "' renders no MSAA";
    const Foveation settings{0.5f, 0.5f, 0.1f};
    const Scene scene = testing::lit_boxes_scene();
    for (StereoMode mode : kModes) {
        RendererOptions full = options_for(mode), fov = foveated(mode, settings);
        full.msaa = fov.msaa = samples;
        StereoRenderer fov_renderer(ctx(), hmd_, scene, fov);
        const auto ms = fov_renderer.multisampled_passes();
        EXPECT_NE(std::find(ms.begin(), ms.end(), "forward_inset"), ms.end()) << to_string(mode);
        fov_renderer.render(Pose{});
        const StereoImages foveated_frame = fov_renderer.read_back();
        const StereoImages full_frame = testing::render_once(ctx(), hmd_, scene, Pose{}, full);
        const StereoImages single = testing::render_once(ctx(), hmd_, scene, Pose{}, options_for(mode));
        const auto foveated_error = centre(mode, settings, foveated_frame, full_frame, "msaa foveated vs full");
        const auto msaa_itself = centre(mode, settings, single, full_frame, "1 sample vs msaa (full)");
        expect_centre_matches(foveated_error, msaa_itself, mode, "MSAA");
    }
}

// The governor's MSAA knob (set_msaa) works foveated: up to the device's count and back to
// 1, each frame the one a renderer built with that count renders, byte for byte.
TEST_F(FoveatedEffects, MsaaKnobRendersAsBuiltWhenFoveated) {
    const uint32_t samples = most_samples(ctx());
    if (samples < 2) GTEST_SKIP() << "device '" << ctx().device_name() << "' renders no MSAA";
    const Foveation settings{0.5f, 0.5f, 0.1f};
    const Scene scene = testing::lit_boxes_scene();
    for (StereoMode mode : kModes) {
        StereoRenderer renderer(ctx(), hmd_, scene, foveated(mode, settings));
        renderer.render(Pose{});
        for (uint32_t count : {samples, 1u}) {
            renderer.set_msaa(count);
            renderer.render(Pose{});
            const StereoImages moved = renderer.read_back();
            RendererOptions options = foveated(mode, settings);
            options.msaa = count;
            const StereoImages built = testing::render_once(ctx(), hmd_, scene, Pose{}, options);
            for (uint32_t eye : testing::judged_eyes(ctx(), mode))
                EXPECT_EQ(testing::max_channel_difference(moved.panel[eye], built.panel[eye]), 0)
                    << to_string(mode) << " eye " << eye << ", " << count << " samples";
        }
    }
}

}  // namespace
}  // namespace parallax
