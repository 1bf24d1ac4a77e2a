// A small emissive marker at a known world position lands, in both HDR eye images, at
// the pixel the OpenXR projection convention predicts (docs/formats.md), within 0.5 px;
// the stereo disparity matches ipd·width / (−z·(tan r − tan l)). Both stereo modes.
#include <cmath>

#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

struct Expected {
    double col, row;
};

Expected project(const glm::vec3& eye_space, const EyeFov& fov, uint32_t w, uint32_t h) {
    const double x = eye_space.x / -eye_space.z, y = eye_space.y / -eye_space.z;
    const double tl = std::tan(fov.angle_left), tr = std::tan(fov.angle_right);
    const double tu = std::tan(fov.angle_up), td = std::tan(fov.angle_down);
    return {(x - tl) / (tr - tl) * w, (tu - y) / (tu - td) * h};
}

class ProjectionTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

TEST_P(ProjectionTest, MarkerLandsWhereTheConventionSays) {
    const EyeFov left{-0.90f, 0.75f, 0.85f, -0.90f}, right{-0.75f, 0.90f, 0.85f, -0.90f};
    const HmdProfile hmd = small_hmd(240, 200, left, right);
    const glm::vec3 marker(0.15f, 0.1f, -2.0f);
    Scene scene;
    add_emissive_square(scene, marker, 0.06f, glm::vec3(4.0f));
    RendererOptions options;
    options.stereo = GetParam();
    options.hdr_output = true;
    options.distortion = false;
    const Pose head;  // origin, looking down -Z
    const StereoImages images = render_once(ctx(), hmd, scene, head, options);
    ASSERT_EQ(images.hdr_width, 240u);
    for (int eye = 0; eye < 2; ++eye) {
        const float eye_x = (eye == 0 ? -0.5f : 0.5f) * hmd.ipd_m;
        const Expected e = project(marker - glm::vec3(eye_x, 0, 0), hmd.fov[eye], 240, 200);
        const Centroid c = bright_centroid(images.hdr[eye], images.hdr_width, images.hdr_height, 1.0f);
        ASSERT_GT(c.weight, 0.0) << "marker not visible in eye " << eye;
        EXPECT_NEAR(c.col, e.col, 0.5) << "eye " << eye;
        EXPECT_NEAR(c.row, e.row, 0.5) << "eye " << eye;
    }
}

TEST_P(ProjectionTest, DisparityMatchesIpdOverDepth) {
    const EyeFov fov{-0.8f, 0.8f, 0.7f, -0.7f};
    const HmdProfile hmd = small_hmd(256, 224, fov, fov, 0.064f);
    RendererOptions options;
    options.stereo = GetParam();
    options.hdr_output = true;
    options.distortion = false;
    for (float z : {-0.6f, -1.5f, -4.0f}) {
        Scene scene;
        add_emissive_square(scene, glm::vec3(0.0f, 0.0f, z), 0.02f * -z, glm::vec3(4.0f));
        const StereoImages images = render_once(ctx(), hmd, scene, Pose{}, options);
        const Centroid l = bright_centroid(images.hdr[0], images.hdr_width, images.hdr_height, 1.0f);
        const Centroid r = bright_centroid(images.hdr[1], images.hdr_width, images.hdr_height, 1.0f);
        ASSERT_GT(l.weight, 0.0);
        ASSERT_GT(r.weight, 0.0);
        const double expected = hmd.ipd_m * 256 / (-z * (std::tan(fov.angle_right) - std::tan(fov.angle_left)));
        EXPECT_NEAR(l.col - r.col, expected, 0.5) << "z = " << z;
        EXPECT_NEAR(l.row, r.row, 0.25) << "z = " << z;
    }
}

INSTANTIATE_TEST_SUITE_P(BothModes, ProjectionTest, ::testing::Values(StereoMode::Multiview, StereoMode::TwoPass),
                         [](const auto& info) { return std::string(to_string(info.param)); });

}  // namespace
}  // namespace parallax::testing
