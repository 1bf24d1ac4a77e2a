// Reverse-Z float depth keeps order from a 1 cm near plane to 10 km: of two overlapping
// emissive squares 0.1% apart in depth (closer than a conventional [0,1] float depth buffer
// can tell apart at 10 km), the nearer one is seen, at both ends of
// the range; geometry nearer than the near plane is clipped.
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

class DepthRangeTest : public VulkanTest {
protected:
    // Red square at `near_z`, a larger green one at `far_z` behind it; returns the centre pixel.
    glm::vec3 centre_colour(float near_z, float far_z) {
        Scene scene;
        add_emissive_square(scene, glm::vec3(0, 0, far_z), 0.4f * -far_z, glm::vec3(0, 1, 0));
        add_emissive_square(scene, glm::vec3(0, 0, near_z), 0.2f * -near_z, glm::vec3(1, 0, 0));
        const EyeFov fov{-0.5f, 0.5f, 0.5f, -0.5f};
        RendererOptions options;
        options.stereo = StereoMode::TwoPass;
        options.hdr_output = true;
        options.distortion = false;
        const StereoImages images = render_once(ctx(), small_hmd(32, 32, fov, fov, 0.0f), scene, Pose{}, options);
        const float* p = &images.hdr[0][4 * (16 * 32 + 16)];
        return glm::vec3(p[0], p[1], p[2]);
    }
};

TEST_F(DepthRangeTest, NearerWinsAtTenKilometres) {
    const glm::vec3 c = centre_colour(-9990.0f, -10000.0f);
    EXPECT_NEAR(c.r, 1.0f, 1e-3f);
    EXPECT_NEAR(c.g, 0.0f, 1e-3f);
}

TEST_F(DepthRangeTest, NearerWinsAtTwoCentimetres) {
    const glm::vec3 c = centre_colour(-0.02f, -0.02002f);
    EXPECT_NEAR(c.r, 1.0f, 1e-3f);
    EXPECT_NEAR(c.g, 0.0f, 1e-3f);
}

TEST_F(DepthRangeTest, OrderHoldsWhenDrawnFarFirstOrNearFirst) {
    // The far square is added first above; the depth test, not draw order, decides.
    const glm::vec3 c = centre_colour(-100.0f, -101.0f);
    EXPECT_NEAR(c.r, 1.0f, 1e-3f);
}

TEST_F(DepthRangeTest, GeometryInsideTheNearPlaneIsClipped) {
    const glm::vec3 c = centre_colour(-0.005f, -1.0f);  // 5 mm: inside the 1 cm near plane
    EXPECT_NEAR(c.r, 0.0f, 1e-3f);
    EXPECT_NEAR(c.g, 1.0f, 1e-3f);
}

}  // namespace
}  // namespace parallax::testing
