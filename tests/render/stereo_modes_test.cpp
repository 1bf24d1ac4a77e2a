// Multiview (both eyes in one pass) and the two-pass fallback render the same images,
// and culling with the one frustum that encloses both eyes drops only what neither sees.
#include <algorithm>
#include <type_traits>

#include "render/multiview_probe.hpp"
#include "render/stereo_views.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

// The renderer keeps its scene by reference, so a temporary scene must not compile (it
// dangled: the first frame read freed memory).
static_assert(std::is_constructible_v<StereoRenderer, vk::VulkanContext&, const HmdProfile&, const Scene&, const RendererOptions&>);
static_assert(!std::is_constructible_v<StereoRenderer, vk::VulkanContext&, const HmdProfile&, Scene&&, const RendererOptions&>);

class StereoModesTest : public VulkanTest {
protected:
    void expect_modes_match(const Scene& scene);
};

TEST_F(StereoModesTest, MultiviewAndTwoPassMatch) {
    if (const auto reason = multiview_view1_skip_reason(ctx())) GTEST_SKIP() << *reason;
    expect_modes_match(lit_boxes_scene());
}

// Where the driver gets multiview right (one emissive draw that needs no clipping), the
// whole frame is right in both views: the HDR image and, after the image passes (composite,
// then the panel pass: none, the lens mesh or the per-pixel reference), both panels. The
// panels failed here while the image passes drew one oversized, clipped triangle
// (fullscreen_quad.hpp): view 0 came out with view 1's constants, view 1 not at all.
TEST_F(StereoModesTest, MultiviewAndTwoPassMatchOnASingleDraw) {
    Scene scene;
    add_emissive_square(scene, glm::vec3(0.1f, 0.0f, -1.0f), 0.2f, glm::vec3(0.7f, 0.4f, 0.2f));
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    HmdProfile hmd = small_hmd(64, 64, fov, fov);
    hmd.distortion = {0.22f, 0.24f, {0.994f, 1.0f, 1.012f}};
    struct Panel { const char* name; bool distortion; DistortionPath path; };
    for (const Panel panel : {Panel{"no distortion", false, DistortionPath::Mesh}, Panel{"lens mesh", true, DistortionPath::Mesh},
                              Panel{"per-pixel", true, DistortionPath::PerPixel}}) {
        RendererOptions options;
        options.hdr_output = true;
        options.distortion = panel.distortion;
        options.distortion_path = panel.path;
        options.stereo = StereoMode::Multiview;
        const StereoImages multiview = render_once(ctx(), hmd, scene, Pose{}, options);
        options.stereo = StereoMode::TwoPass;
        const StereoImages two_pass = render_once(ctx(), hmd, scene, Pose{}, options);
        for (int eye = 0; eye < 2; ++eye) {
            EXPECT_LE(max_channel_difference(multiview.hdr[eye], two_pass.hdr[eye]), 1.0f / 255.0f)
                << panel.name << ", eye " << eye;
            EXPECT_LE(max_channel_difference(multiview.panel[eye], two_pass.panel[eye]), 1) << panel.name << ", eye " << eye;
        }
        // Not trivially equal: the square is in both panels.
        const auto lit = [](const std::vector<uint8_t>& rgba) {
            return std::count_if(rgba.begin(), rgba.end(), [](uint8_t v) { return v > 32; });
        };
        EXPECT_GT(lit(two_pass.panel[0]), 20) << panel.name;
        EXPECT_GT(lit(two_pass.panel[1]), 20) << panel.name;
    }
}

// The probe's verdict is the truth about the full scene, not a guess about the driver.
TEST_F(StereoModesTest, ProbeVerdictMatchesADirectComparison) {
    const MultiviewProbe probe = probe_multiview(ctx());
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    const HmdProfile hmd = small_hmd(64, 64, fov, fov);
    RendererOptions options;
    options.hdr_output = true;
    options.distortion = false;
    const StereoImages multiview = render_once(ctx(), hmd, lit_boxes_scene(), Pose{}, options);
    options.stereo = StereoMode::TwoPass;
    const StereoImages two_pass = render_once(ctx(), hmd, lit_boxes_scene(), Pose{}, options);
    const float diff = std::max(max_channel_difference(multiview.hdr[0], two_pass.hdr[0]),
                                max_channel_difference(multiview.hdr[1], two_pass.hdr[1]));
    EXPECT_EQ(probe.multiview_correct, diff <= 1.0f / 255.0f) << "probe " << probe.max_difference << ", scene " << diff;
}

void StereoModesTest::expect_modes_match(const Scene& scene) {
    const EyeFov left{-0.90f, 0.75f, 0.85f, -0.90f}, right{-0.75f, 0.90f, 0.85f, -0.90f};
    HmdProfile hmd = small_hmd(160, 144, left, right);
    hmd.distortion = {0.22f, 0.24f, {0.994f, 1.0f, 1.012f}};
    RendererOptions options;
    options.hdr_output = true;
    options.stereo = StereoMode::Multiview;
    const StereoImages multiview = render_once(ctx(), hmd, scene, Pose{}, options);
    options.stereo = StereoMode::TwoPass;
    const StereoImages two_pass = render_once(ctx(), hmd, scene, Pose{}, options);
    for (int eye = 0; eye < 2; ++eye) {
        const int diff = max_channel_difference(multiview.panel[eye], two_pass.panel[eye]);
        EXPECT_LE(diff, 1) << "eye " << eye;
        if (diff > 1) {
            save_panels(multiview, "stereo_modes_multiview");
            save_panels(two_pass, "stereo_modes_two_pass");
        }
        EXPECT_LE(max_channel_difference(multiview.hdr[eye], two_pass.hdr[eye]), 1.0f / 255.0f) << "eye " << eye;
    }
    // Not trivially equal: the eyes differ from each other and the frame is not empty.
    EXPECT_GT(max_channel_difference(multiview.panel[0], multiview.panel[1]), 16);
}

TEST_F(StereoModesTest, CullingFrustumEnclosesBothEyes) {
    const EyeFov left{-0.90f, 0.75f, 0.85f, -0.90f}, right{-0.75f, 0.90f, 0.85f, -0.90f};
    const HmdProfile hmd = small_hmd(64, 64, left, right, 0.064f);
    const auto eyes = eye_views(hmd, Pose{});
    const Frustum f = stereo_cull_frustum(eyes, Pose{});
    const glm::mat4 identity(1.0f);
    auto visible = [&](glm::vec3 p) { return intersects(f, identity, p - glm::vec3(1e-4f), p + glm::vec3(1e-4f)); };
    // Just inside the left eye's left edge and the right eye's right edge at 1 m.
    EXPECT_TRUE(visible(glm::vec3(-0.032f + std::tan(-0.90f) * 0.999f, 0.0f, -1.0f)));
    EXPECT_TRUE(visible(glm::vec3(0.032f + std::tan(0.90f) * 0.999f, 0.0f, -1.0f)));
    EXPECT_FALSE(visible(glm::vec3(-0.032f + std::tan(-0.90f) * 1.01f, 0.0f, -1.0f)));
    EXPECT_FALSE(visible(glm::vec3(0.0f, 0.0f, 1.0f)));       // behind
    EXPECT_FALSE(visible(glm::vec3(0.0f, 0.0f, -0.005f)));    // nearer than 1 cm
    EXPECT_FALSE(visible(glm::vec3(0.0f, 2.0f, -1.0f)));      // above
    EXPECT_TRUE(visible(glm::vec3(0.0f, 0.0f, -10000.0f)));   // 10 km: no far plane
}

TEST_F(StereoModesTest, ObjectsBehindTheHeadAreCulled) {
    Scene scene = lit_boxes_scene();
    const size_t in_view = scene.instances.size();
    add_box(scene, glm::vec3(0, 0, 3), glm::vec3(0.5f), Material{});
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    StereoRenderer renderer(ctx(), small_hmd(32, 32, fov, fov), scene, RendererOptions{});
    const FrameStats stats = renderer.render(Pose{});
    EXPECT_EQ(stats.draws, in_view);
    EXPECT_EQ(stats.culled, 1u);
}

}  // namespace
}  // namespace parallax::testing

