// The forward pass writes the display image itself when nothing else reads its HDR output
// (StereoRenderer::writes_display_directly, docs/rendering.md "The display image from the
// forward pass"): then the frame has no composite, and its images are the composite's.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/stereo_renderer.hpp"
#include "glare_testing.hpp"
#include "render_testing.hpp"

namespace parallax {
namespace {

using testing::VulkanTest;

bool has_pass(const StereoRenderer& renderer, const std::string& name) {
    const std::vector<std::string> names = renderer.pass_names();
    return std::find(names.begin(), names.end(), name) != names.end();
}

RendererOptions options_for(StereoMode mode, bool from_forward) {
    RendererOptions options;
    options.stereo = mode;
    options.display_output = true;
    options.display_from_forward = from_forward;
    return options;
}

// The lit boxes (a directional light, a constant environment behind them: the sky's pipeline
// writes the background) plus the extremes: a 10^6-radiance square, which both paths clamp
// to white, and a black one.
Scene extremes_scene() {
    Scene scene = testing::lit_boxes_scene();
    testing::add_emissive_square(scene, glm::vec3(0.6f, -0.3f, -2.0f), 0.3f, glm::vec3(1e6f));
    Material black;
    black.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    black.roughness_factor = 1.0f;
    testing::add_box(scene, glm::vec3(-0.7f, -0.4f, -1.5f), glm::vec3(0.2f), black);
    return scene;
}

class DisplayFromForwardTest : public VulkanTest {};

// Without effects the composite is gone from the graph; asked not to, the frame keeps it.
TEST_F(DisplayFromForwardTest, AFrameWithoutEffectsHasNoComposite) {
    const Scene scene = extremes_scene();
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer direct(ctx(), testing::vive_at_two_fifths(), scene, options_for(mode, true));
        EXPECT_TRUE(direct.display_from_forward());
        EXPECT_FALSE(has_pass(direct, "composite"));
        EXPECT_TRUE(has_pass(direct, "forward"));
        EXPECT_TRUE(has_pass(direct, "lens_mesh"));
        StereoRenderer composite(ctx(), testing::vive_at_two_fifths(), scene, options_for(mode, false));
        EXPECT_FALSE(composite.display_from_forward());
        EXPECT_TRUE(has_pass(composite, "composite"));
    }
}

// The same display and panel images either way, within one 8-bit step: the composite
// encodes the half-float value the forward pass stored, the forward pass the value it
// computed. The 10^6 square is white and the black box black in both.
TEST_F(DisplayFromForwardTest, TheImagesAreTheCompositesWithinOneStep) {
    const Scene scene = extremes_scene();
    const Pose head{};
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        const StereoImages direct =
            testing::render_once(ctx(), testing::vive_at_two_fifths(), scene, head, options_for(mode, true));
        const StereoImages composite =
            testing::render_once(ctx(), testing::vive_at_two_fifths(), scene, head, options_for(mode, false));
        for (uint32_t eye : testing::judged_eyes(ctx(), mode)) {
            const std::vector<uint8_t>& a = direct.display[eye];
            const std::vector<uint8_t>& b = composite.display[eye];
            ASSERT_EQ(a.size(), b.size());
            EXPECT_LE(testing::max_channel_difference(a, b), 1) << "eye " << eye << " display";
            EXPECT_LE(testing::max_channel_difference(direct.panel[eye], composite.panel[eye]), 1)
                << "eye " << eye << " panel";
            size_t white = 0, dark = 0, differing = 0;
            for (size_t i = 0; i + 3 < a.size(); i += 4) {
                white += a[i] == 255 && a[i + 1] == 255 && a[i + 2] == 255;
                dark += a[i] == 0 && a[i + 1] == 0 && a[i + 2] == 0;
                for (size_t c = 0; c < 3; ++c) differing += a[i + c] != b[i + c];
            }
            EXPECT_GT(white, 100u) << "eye " << eye << ": the 10^6 square clamps to white";
            EXPECT_GT(dark, 100u) << "eye " << eye << ": the black box";
            // Encoded sRGB, not linear: the grey floor's mid-tones sit well above their
            // linear values, so a missing encoding shows as most channels off by more than 1.
            EXPECT_LT(differing, a.size() / 4 / 10) << "eye " << eye << ": under a tenth of the channels differ at all";
        }
    }
}

// Each reason the composite stays: tone mapping reads the HDR image, a blended material
// blends in linear radiance, a multisampled frame resolves linear values, `--hdr` reads the
// HDR image back.
TEST_F(DisplayFromForwardTest, TheCompositeStaysWhereTheHdrImageIsNeeded) {
    const HmdProfile hmd = testing::vive_at_two_fifths();
    const RendererOptions plain = options_for(StereoMode::TwoPass, true);
    const Scene scene = extremes_scene();  // outlives its renderers
    {
        Scene toned = extremes_scene();
        toned.effects.tonemap = TonemapEffect{};
        StereoRenderer renderer(ctx(), hmd, toned, plain);
        EXPECT_FALSE(renderer.display_from_forward()) << "tone mapping";
        EXPECT_TRUE(has_pass(renderer, "composite"));
    }
    {
        Scene blended = extremes_scene();
        Material glass;
        glass.base_color_factor = glm::vec4(0.2f, 0.4f, 0.9f, 0.5f);
        glass.alpha_mode = AlphaMode::Blend;
        testing::add_box(blended, glm::vec3(0.0f, 0.0f, -1.2f), glm::vec3(0.2f), glass);
        StereoRenderer renderer(ctx(), hmd, blended, plain);
        EXPECT_FALSE(renderer.display_from_forward()) << "a blended material";
    }
    {
        RendererOptions hdr = plain;
        hdr.hdr_output = true;
        StereoRenderer renderer(ctx(), hmd, scene, hdr);
        EXPECT_FALSE(renderer.display_from_forward()) << "--hdr";
    }
    const std::vector<uint32_t> counts = supported_sample_counts(ctx());
    const uint32_t most = *std::max_element(counts.begin(), counts.end());
    if (most > 1) {
        StereoRenderer renderer(ctx(), hmd, scene, plain);
        ASSERT_TRUE(renderer.display_from_forward());
        renderer.set_msaa(most);
        renderer.render(Pose{});
        EXPECT_FALSE(renderer.display_from_forward()) << "multisampled";
        EXPECT_TRUE(has_pass(renderer, "composite"));
        renderer.set_msaa(1);
        renderer.render(Pose{});
        EXPECT_TRUE(renderer.display_from_forward()) << "one sample again";
        EXPECT_FALSE(has_pass(renderer, "composite"));
    }
}

}  // namespace
}  // namespace parallax
