// The spot light's shadow map in real renders (validation on): a box above a plane under a
// shadowed spot light. The CPU predicts every plane pixel's shadow by casting its ray onto
// the plane and a ray from there to the light; pixels near a predicted edge or near the
// cone's rim are not judged.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "render/passes/spot_shadow_pass.hpp"
#include "tests/render/render_testing.hpp"
#include "tests/render/shadow_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 256;
const Box kPlane{{0.0f, -0.05f, -6.0f}, {16.0f, 0.1f, 16.0f}};  // top face y = 0
const Box kCaster{{0.0f, 0.5f, -3.2f}, glm::vec3(0.6f)};
const glm::vec3 kLightPosition{2.5f, 3.0f, -4.0f};
const glm::vec3 kLightDirection = glm::normalize(glm::vec3(-2.5f, -3.0f, 1.5f));  // the shadow falls beside the box
constexpr float kInner = 0.5f, kOuter = 0.7f;

Scene spot_scene(bool shadows, float strength = 1.0f, int pcf_radius = 1) {
    Scene scene;
    scene.name = "spot shadow box";
    const Material white = matte_white();
    add_box(scene, kPlane.centre, kPlane.size, white);
    add_box(scene, kCaster.centre, kCaster.size, white);
    Light spot;
    spot.type = Light::Type::Spot;
    spot.position = kLightPosition;
    spot.direction = kLightDirection;
    spot.inner_cone = kInner;
    spot.outer_cone = kOuter;
    spot.intensity = 300.0f;
    spot.shadow.enabled = shadows;
    spot.shadow.resolution = 1024;
    spot.shadow.strength = strength;
    spot.shadow.pcf_radius = pcf_radius;
    scene.lights.push_back(spot);
    return scene;  // no environment: a shadowed plane pixel is black
}

HmdProfile hmd() {
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    return small_hmd(kSize, kSize, fov, fov);
}

// Whether the plane point the eye sees at a pixel is certainly lit or certainly shadowed
// by the box: `margin` (5 cm + 2 % of the distance) from any predicted edge, and inside
// the cone away from its rim (where the unshadowed light fades to nothing).
PlanePixel classify(const EyeView& eye, uint32_t col, uint32_t row) {
    const glm::vec3 dir = pixel_ray(eye, col, row, kSize);
    PlanePixel px;
    if (dir.y >= -1e-4f) return px;
    const float t = -eye.position.y / dir.y;
    px.world = eye.position + t * dir;
    if (auto tb = hit_box(eye.position, dir, kCaster, 0.05f); tb && *tb < t) return px;  // the box hides it
    const glm::vec3 to_light = kLightPosition - px.world;
    const float light_distance = glm::length(to_light);
    if (std::acos(glm::dot(-to_light / light_distance, kLightDirection)) > kOuter - 0.06f) return px;
    const float margin = 0.05f + 0.02f * t;
    const auto grown = hit_box(px.world, to_light / light_distance, kCaster, margin);
    const auto shrunk = hit_box(px.world, to_light / light_distance, kCaster, -margin);
    const bool shadowed = shrunk && *shrunk < light_distance, maybe = grown && *grown < light_distance;
    px.predicted = shadowed ? Predicted::Shadowed : maybe ? Predicted::Skip : Predicted::Lit;
    return px;
}

const float* pixel(const std::vector<float>& rgba, uint32_t col, uint32_t row) { return &rgba[4 * (row * kSize + col)]; }

class SpotShadowTest : public VulkanTest {
protected:
    StereoImages render(const Scene& scene, StereoMode mode) {
        RendererOptions options;
        options.stereo = mode;
        options.distortion = false;
        options.hdr_output = true;
        return render_once(ctx(), hmd(), scene, looking_down(), options);
    }

    // Dark where the CPU predicts shadow, equal to the unshadowed render where it predicts
    // light (any acne would darken it).
    void expect_predicted(const StereoImages& images, const StereoImages& reference, int eye) {
        const auto eyes = eye_views(hmd(), looking_down());
        ASSERT_EQ(images.hdr_width, kSize);
        int shadow_count = 0, lit_count = 0, wrong_dark = 0, wrong_lit = 0;
        float worst_lit_error = 0.0f;
        for (uint32_t row = 0; row < kSize; ++row)
            for (uint32_t col = 0; col < kSize; ++col) {
                const PlanePixel px = classify(eyes[eye], col, row);
                if (px.predicted == Predicted::Skip) continue;
                const float got = pixel(images.hdr[eye], col, row)[1];
                const float unshadowed = pixel(reference.hdr[eye], col, row)[1];
                ASSERT_GT(unshadowed, 0.05f) << "eye " << eye << " " << col << "," << row;
                if (px.predicted == Predicted::Shadowed) {
                    ++shadow_count;
                    wrong_lit += got > 0.05f * unshadowed;
                } else {
                    ++lit_count;
                    const float error = std::abs(got - unshadowed) / unshadowed;
                    worst_lit_error = std::max(worst_lit_error, error);
                    wrong_dark += error > 0.02f;
                }
            }
        EXPECT_GE(shadow_count, 100) << "too few predicted shadow pixels";
        EXPECT_GE(lit_count, 1000);
        EXPECT_EQ(wrong_lit, 0) << "predicted-shadow pixels that are lit";
        EXPECT_EQ(wrong_dark, 0) << "predicted-lit pixels darker than unshadowed (acne); worst " << worst_lit_error;
    }
};

// Both eyes, both stereo modes: multiview's right eye is its own test, reported as skipped
// on a driver that renders multiview's view 1 wrongly (multiview_view1_skip_reason).
TEST_F(SpotShadowTest, PredictedShadowIsDarkAndTheRestLit) {
    const StereoImages images = render(spot_scene(true), StereoMode::TwoPass);
    const StereoImages reference = render(spot_scene(false), StereoMode::TwoPass);
    for (int e = 0; e < 2; ++e) {
        SCOPED_TRACE(e == 0 ? "left" : "right");
        expect_predicted(images, reference, e);
    }
}

TEST_F(SpotShadowTest, MultiviewLeftEyeShadowIsDarkAndTheRestLit) {
    expect_predicted(render(spot_scene(true), StereoMode::Multiview), render(spot_scene(false), StereoMode::Multiview), 0);
}

TEST_F(SpotShadowTest, MultiviewRightEyeShadowIsDarkAndTheRestLit) {
    if (const auto reason = multiview_view1_skip_reason(ctx())) GTEST_SKIP() << *reason;
    expect_predicted(render(spot_scene(true), StereoMode::Multiview), render(spot_scene(false), StereoMode::Multiview), 1);
}

// A point the left eye sees in shadow is dark where the right eye sees it too: one map,
// fitted to the light alone.
TEST_F(SpotShadowTest, BothEyesAgreeOnShadowedPoints) {
    const auto eyes = eye_views(hmd(), looking_down());
    const StereoImages images = render(spot_scene(true), StereoMode::TwoPass);
    const auto pairs = shadowed_in_both_eyes(eyes, kSize, [](const EyeView& eye, uint32_t col, uint32_t row) {
        return classify(eye, col, row);
    });
    for (const auto& [left, right] : pairs) {
        EXPECT_LT(pixel(images.hdr[0], left.x, left.y)[1], 1e-3f);
        EXPECT_LT(pixel(images.hdr[1], right.x, right.y)[1], 1e-3f);
    }
    EXPECT_GT(pairs.size(), 50u);
}

// Strength below 1 only darkens: at 0.5 a shadowed plane point keeps half the light.
TEST_F(SpotShadowTest, StrengthHalfDarkensToHalf) {
    const auto eyes = eye_views(hmd(), looking_down());
    const StereoImages images = render(spot_scene(true, 0.5f), StereoMode::TwoPass);
    const StereoImages reference = render(spot_scene(false), StereoMode::TwoPass);
    int checked = 0;
    for (uint32_t row = 0; row < kSize; ++row)
        for (uint32_t col = 0; col < kSize; ++col) {
            if (classify(eyes[0], col, row).predicted != Predicted::Shadowed) continue;
            ++checked;
            const float unshadowed = pixel(reference.hdr[0], col, row)[1];
            EXPECT_NEAR(pixel(images.hdr[0], col, row)[1], 0.5f * unshadowed, 0.01f * unshadowed + 1e-3f);
        }
    EXPECT_GT(checked, 100);
}

std::vector<std::string> timed_passes(vk::VulkanContext& ctx, const Scene& scene) {
    RendererOptions options;
    options.distortion = false;
    StereoRenderer renderer(ctx, hmd(), scene, options);
    std::vector<std::string> names;
    for (const PassTime& p : renderer.render(looking_down()).passes) names.push_back(p.pass);
    return names;
}

// The report's passes: no spot_shadow entry without a shadow-casting spot light; with one,
// it runs first; alongside the directional light's cascades, both run.
TEST_F(SpotShadowTest, NoSpotShadowMeansNoPass) {
    const Scene without = spot_scene(false);
    auto names = timed_passes(ctx(), without);
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(std::count(names.begin(), names.end(), "spot_shadow"), 0);
    const Scene lit = lit_boxes_scene();
    names = timed_passes(ctx(), lit);
    EXPECT_EQ(std::count(names.begin(), names.end(), "spot_shadow"), 0);
    const Scene with = spot_scene(true);
    names = timed_passes(ctx(), with);
    ASSERT_FALSE(names.empty());
    EXPECT_EQ(names.front(), "spot_shadow");
    EXPECT_EQ(std::count(names.begin(), names.end(), "shadow"), 0);
    Scene both = spot_scene(true);
    Light sun;
    sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    sun.shadow.enabled = true;
    both.lights.push_back(sun);
    names = timed_passes(ctx(), both);
    EXPECT_EQ(std::count(names.begin(), names.end(), "spot_shadow"), 1);
    EXPECT_EQ(std::count(names.begin(), names.end(), "shadow"), 1);
}

// The spot map's PCF radius, as the cascades' (ShadowTest.PcfRadiusZeroIsHardAndLarger...):
// r = 0 is one nearest tap, so a lit plane pixel is either the unshadowed value or dark;
// r = 1 and r = 3 leave intermediates along the edge, r = 3 over a wider band. A renderer
// that ignored the setting (`frame.spot_shadow.filtering.z`, shadow_sampling.glsl) fails one
// side.
TEST_F(SpotShadowTest, PcfRadiusZeroIsHardAndLargerRadiiSoftenTheEdges) {
    const StereoImages reference = render(spot_scene(false), StereoMode::TwoPass);
    int counts[3] = {0, 0, 0};
    const int radii[3] = {0, 1, 3};
    for (int i = 0; i < 3; ++i) {
        const StereoImages images = render(spot_scene(true, 1.0f, radii[i]), StereoMode::TwoPass);
        for (uint32_t row = 0; row < kSize; ++row)
            for (uint32_t col = 0; col < kSize; ++col) {
                const float unshadowed = pixel(reference.hdr[0], col, row)[1];
                if (unshadowed < 0.05f) continue;  // outside the cone, or facing away from the light
                const float ratio = pixel(images.hdr[0], col, row)[1] / unshadowed;
                counts[i] += ratio > 0.05f && ratio < 0.95f;
            }
    }
    EXPECT_EQ(counts[0], 0) << "r = 0: one tap per pixel, nothing between shadow and light";
    EXPECT_GT(counts[1], 30) << "r = 1: a 3x3 kernel softens the edges";
    EXPECT_GT(counts[2], 2 * counts[1]) << "r = 3: a 7x7 kernel softens them over a wider band";
    std::printf("intermediate plane pixels, spot PCF r = 0 / 1 / 3: %d / %d / %d\n", counts[0], counts[1], counts[2]);
}

}  // namespace
}  // namespace parallax::testing
