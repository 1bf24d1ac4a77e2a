// Cascaded shadow maps in real renders (validation on): boxes above a plane under a
// directional light, one box in each cascade. The CPU predicts every plane pixel's shadow
// by casting its ray onto the plane and a ray from there toward the light; pixels within a
// margin of a predicted shadow edge are not judged.
#include <algorithm>
#include <cstdio>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "render/passes/shadow_pass.hpp"
#include "render/shadow_cascades.hpp"
#include "tests/render/render_testing.hpp"
#include "tests/render/shadow_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 256;
constexpr float kPlaneHalf = 20.0f;  // the plane's top face is y = 0, x in ±20, z in [-40, 0]

// Near, middle and far casters: view depths ≈ 2, 6 and 15 m fall in cascades 0, 1 and 2.
const std::vector<Box> kBoxes = {{{-0.3f, 0.35f, -1.4f}, glm::vec3(0.3f)},
                      {{0.0f, 0.6f, -6.0f}, glm::vec3(0.8f)},
                      {{0.5f, 1.2f, -16.0f}, glm::vec3(2.0f)}};

const glm::vec3 kLightDirection = glm::normalize(glm::vec3(0.6f, -1.0f, 0.1f));

// A thin rod along the view direction: its shadow runs from depth ≈ 1.7 m to 10 m, across
// the cascade 0/1 and 1/2 boundaries (3.5 and 8.6 m).
const std::vector<Box> kRod = {{{0.0f, 0.5f, -6.0f}, {0.3f, 0.3f, 10.0f}}};

Scene shadow_scene(bool shadows, const std::vector<Box>& boxes = kBoxes) {
    Scene scene;
    scene.name = "shadow boxes";
    const Material white = matte_white();
    add_box(scene, glm::vec3(0.0f, -0.05f, -kPlaneHalf), glm::vec3(2 * kPlaneHalf, 0.1f, 2 * kPlaneHalf), white);
    for (const Box& b : boxes) add_box(scene, b.centre, b.size, white);
    Light sun;
    sun.direction = kLightDirection;
    sun.intensity = 3.0f;
    sun.shadow.enabled = shadows;
    sun.shadow.cascades = 3;
    sun.shadow.resolution = 1024;
    scene.lights.push_back(sun);
    return scene;  // no environment: a shadowed plane pixel is black
}

HmdProfile hmd() {
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    return small_hmd(kSize, kSize, fov, fov);
}

// What the eye sees at a pixel: the plane (not hidden by a box), and whether the plane
// point is certainly lit or certainly shadowed by the boxes, `margin` from any edge.
PlanePixel classify(const EyeView& eye, uint32_t col, uint32_t row, const std::vector<Box>& boxes = kBoxes,
                    std::optional<float> fixed_margin = std::nullopt) {
    const glm::vec3 dir = pixel_ray(eye, col, row, kSize);
    PlanePixel px;
    if (dir.y >= -1e-4f) return px;
    const float t = -eye.position.y / dir.y;
    px.world = eye.position + t * dir;
    if (std::abs(px.world.x) > kPlaneHalf - 1 || px.world.z < -2 * kPlaneHalf + 1 || px.world.z > -0.1f) return px;
    for (const Box& b : boxes)
        if (auto tb = hit_box(eye.position, dir, b, 0.05f); tb && *tb < t) return px;  // a box hides it
    px.view_depth = -(eye.view * glm::vec4(px.world, 1.0f)).z;
    if (px.view_depth > 30.0f) return px;  // the last cascade fades out near its far end
    // Shadow-map texels, PCF and the pixel footprint all grow with distance.
    const float margin = fixed_margin.value_or(0.05f + 0.02f * px.view_depth);
    const glm::vec3 to_light = -kLightDirection;
    bool grown = false, shrunk = false;
    for (const Box& b : boxes) {
        grown |= hit_box(px.world, to_light, b, margin).has_value();
        shrunk |= hit_box(px.world, to_light, b, -margin).has_value();
    }
    px.predicted = shrunk ? Predicted::Shadowed : grown ? Predicted::Skip : Predicted::Lit;
    return px;
}

const float* pixel(const std::vector<float>& rgba, uint32_t col, uint32_t row) { return &rgba[4 * (row * kSize + col)]; }

class ShadowTest : public VulkanTest {
protected:
    StereoImages render(const Scene& scene, StereoMode mode, bool per_eye = false) {
        RendererOptions options;
        options.stereo = mode;
        options.shadow_per_eye = per_eye;
        options.distortion = false;
        options.hdr_output = true;
        return render_once(ctx(), hmd(), scene, looking_down(), options);
    }
};

class PredictedShadowTest : public ShadowTest {
protected:
    // Dark where the CPU predicts shadow, equal to the unshadowed render where it predicts
    // light (any acne would darken it), with enough judged pixels in every cascade.
    void expect_predicted(const StereoImages& images, const StereoImages& reference, int eye) {
        const auto eyes = eye_views(hmd(), looking_down());
        const auto cascades = fit_cascades(eyes, kLightDirection, cascade_settings(shadow_scene(true).lights[0]));
        ASSERT_EQ(cascades.size(), 3u);
        ASSERT_EQ(images.hdr_width, kSize);
        int shadow_count[3] = {0, 0, 0}, lit_count[3] = {0, 0, 0}, wrong_dark = 0, wrong_lit = 0;
        float worst_lit_error = 0.0f;
        for (uint32_t row = 0; row < kSize; ++row)
            for (uint32_t col = 0; col < kSize; ++col) {
                const PlanePixel px = classify(eyes[eye], col, row);
                if (px.predicted == Predicted::Skip) continue;
                int c = 0;
                while (c < 2 && px.view_depth > cascades[c].split_far) ++c;
                const float got = pixel(images.hdr[eye], col, row)[1];
                const float unshadowed = pixel(reference.hdr[eye], col, row)[1];
                ASSERT_GT(unshadowed, 0.05f) << "eye " << eye << " " << col << "," << row;
                if (px.predicted == Predicted::Shadowed) {
                    ++shadow_count[c];
                    wrong_lit += got > 0.05f * unshadowed;
                } else {
                    ++lit_count[c];
                    const float error = std::abs(got - unshadowed) / unshadowed;
                    worst_lit_error = std::max(worst_lit_error, error);
                    wrong_dark += error > 0.02f;
                }
            }
        for (int c = 0; c < 3; ++c) {
            EXPECT_GE(shadow_count[c], 8) << "cascade " << c << " has too few predicted shadow pixels";
            EXPECT_GE(lit_count[c], 50) << "cascade " << c;
        }
        EXPECT_EQ(wrong_lit, 0) << "predicted-shadow pixels that are lit";
        EXPECT_EQ(wrong_dark, 0) << "predicted-lit pixels darker than unshadowed (acne); worst " << worst_lit_error;
    }
};

// In each cascade and in both eyes, in both stereo modes: one test per mode, and
// multiview's right eye on its own, reported as skipped on a driver that renders
// multiview's view 1 wrongly (multiview_view1_skip_reason).
TEST_F(PredictedShadowTest, PredictedShadowIsDarkAndTheRestLitInEveryCascade) {
    const StereoImages images = render(shadow_scene(true), StereoMode::TwoPass);
    const StereoImages reference = render(shadow_scene(false), StereoMode::TwoPass);
    for (int e = 0; e < 2; ++e) {
        SCOPED_TRACE(e == 0 ? "left" : "right");
        expect_predicted(images, reference, e);
    }
}

TEST_F(PredictedShadowTest, MultiviewLeftEyeShadowIsDarkAndTheRestLitInEveryCascade) {
    expect_predicted(render(shadow_scene(true), StereoMode::Multiview),
                     render(shadow_scene(false), StereoMode::Multiview), 0);
}

TEST_F(PredictedShadowTest, MultiviewRightEyeShadowIsDarkAndTheRestLitInEveryCascade) {
    if (const auto reason = multiview_view1_skip_reason(ctx())) GTEST_SKIP() << *reason;
    expect_predicted(render(shadow_scene(true), StereoMode::Multiview),
                     render(shadow_scene(false), StereoMode::Multiview), 1);
}

// The comparison variant (one cascade set per eye) shadows the same points.
TEST_F(PredictedShadowTest, PerEyeCascadeSetsShadowTheSamePoints) {
    const StereoImages images = render(shadow_scene(true), StereoMode::TwoPass, true);
    const StereoImages reference = render(shadow_scene(false), StereoMode::TwoPass);
    for (int e = 0; e < 2; ++e) {
        SCOPED_TRACE(e == 0 ? "left" : "right");
        expect_predicted(images, reference, e);
    }
}

// A point the left eye sees in shadow is dark where the right eye sees it too: one
// cascade set, picked by a view depth both eyes share.
TEST_F(ShadowTest, BothEyesAgreeOnShadowedPoints) {
    const auto eyes = eye_views(hmd(), looking_down());
    const StereoImages images = render(shadow_scene(true), StereoMode::TwoPass);
    const auto pairs = shadowed_in_both_eyes(eyes, kSize, [](const EyeView& eye, uint32_t col, uint32_t row) {
        return classify(eye, col, row);
    });
    for (const auto& [left, right] : pairs) {
        EXPECT_LT(pixel(images.hdr[0], left.x, left.y)[1], 1e-3f);
        EXPECT_LT(pixel(images.hdr[1], right.x, right.y)[1], 1e-3f);
    }
    EXPECT_GT(pairs.size(), 20u);
}

// No seam across a cascade boundary: along the rod's shadow, the rendered shadow's width
// in each image row (one view depth per row) follows the CPU prediction to within 2 pixels,
// in the rows around each boundary as elsewhere, and does not jump between neighbouring rows.
TEST_F(ShadowTest, NoSeamAcrossCascadeBoundaries) {
    const auto eyes = eye_views(hmd(), looking_down());
    const Scene rod = shadow_scene(true, kRod), rod_unshadowed = shadow_scene(false, kRod);
    const auto cascades = fit_cascades(eyes, kLightDirection, cascade_settings(rod.lights[0]));
    const StereoImages images = render(rod, StereoMode::TwoPass);
    const StereoImages reference = render(rod_unshadowed, StereoMode::TwoPass);
    int rows_near_boundary = 0, previous_width = -1, worst_error = 0, worst_jump = 0;
    for (uint32_t row = 0; row < kSize; ++row) {
        int predicted = 0, rendered = 0;
        float depth = 0.0f;
        for (uint32_t col = 0; col < kSize; ++col) {
            const PlanePixel px = classify(eyes[0], col, row, kRod, 0.0f);
            if (px.predicted == Predicted::Skip) continue;
            depth = px.view_depth;
            predicted += px.predicted == Predicted::Shadowed;
            rendered += pixel(images.hdr[0], col, row)[1] < 0.5f * pixel(reference.hdr[0], col, row)[1];
        }
        if (predicted == 0 || depth < 2.5f || depth > 9.5f) {
            previous_width = -1;
            continue;
        }
        for (int c = 0; c < 2; ++c) rows_near_boundary += std::abs(depth - cascades[c].split_far) < 0.5f;
        worst_error = std::max(worst_error, std::abs(rendered - predicted));
        if (previous_width >= 0) worst_jump = std::max(worst_jump, std::abs(rendered - previous_width));
        previous_width = rendered;
    }
    EXPECT_GE(rows_near_boundary, 4);
    EXPECT_LE(worst_error, 2) << "rendered shadow width vs predicted, pixels";
    EXPECT_LE(worst_jump, 2) << "shadow width change between neighbouring rows, pixels";
}

// Strength below 1 only darkens: at 0.5 a shadowed plane point keeps half the light.
TEST_F(ShadowTest, StrengthBelowOneOnlyDarkens) {
    const auto eyes = eye_views(hmd(), looking_down());
    Scene half = shadow_scene(true);
    half.lights[0].shadow.strength = 0.5f;
    const StereoImages images = render(half, StereoMode::TwoPass);
    const StereoImages reference = render(shadow_scene(false), StereoMode::TwoPass);
    int checked = 0;
    for (uint32_t row = 0; row < kSize; ++row)
        for (uint32_t col = 0; col < kSize; ++col) {
            if (classify(eyes[0], col, row).predicted != Predicted::Shadowed) continue;
            ++checked;
            EXPECT_NEAR(pixel(images.hdr[0], col, row)[1], 0.5f * pixel(reference.hdr[0], col, row)[1], 0.01f);
        }
    EXPECT_GT(checked, 50);
}

// Plane pixels (on the plane, not hidden, nearer than 30 m) whose value is strictly between
// shadow and light: 5–95 % of the unshadowed render.
int intermediate_pixels(const StereoImages& images, const StereoImages& reference) {
    const auto eyes = eye_views(hmd(), looking_down());
    int count = 0;
    for (uint32_t row = 0; row < kSize; ++row)
        for (uint32_t col = 0; col < kSize; ++col) {
            const float depth = classify(eyes[0], col, row).view_depth;
            if (depth <= 0.0f || depth > 30.0f) continue;
            const float ratio = pixel(images.hdr[0], col, row)[1] / pixel(reference.hdr[0], col, row)[1];
            count += ratio > 0.05f && ratio < 0.95f;
        }
    return count;
}

// PCF radius: r = 0 is one nearest tap, so every plane pixel is either shadowed or lit;
// r = 1 averages 9 taps and leaves intermediate values along every shadow edge, r = 3 more
// of them. A renderer that ignored the setting fails one side. No blend band here: blending
// two cascades that disagree at an edge would make intermediates of its own.
TEST_F(ShadowTest, PcfRadiusZeroIsHardAndLargerRadiiSoftenTheEdges) {
    const StereoImages reference = render(shadow_scene(false), StereoMode::TwoPass);
    int counts[3] = {0, 0, 0};
    const int radii[3] = {0, 1, 3};
    for (int i = 0; i < 3; ++i) {
        Scene scene = shadow_scene(true);
        scene.lights[0].shadow.pcf_radius = radii[i];
        scene.lights[0].shadow.blend_band = 0.0f;
        counts[i] = intermediate_pixels(render(scene, StereoMode::TwoPass), reference);
    }
    EXPECT_EQ(counts[0], 0) << "r = 0: one tap per pixel, nothing between shadow and light";
    EXPECT_GT(counts[1], 30) << "r = 1: a 3x3 kernel softens the edges";
    EXPECT_GT(counts[2], 2 * counts[1]) << "r = 3: a 7x7 kernel softens them over a wider band";
    std::printf("intermediate plane pixels, PCF r = 0 / 1 / 3: %d / %d / %d\n", counts[0], counts[1], counts[2]);
}

// The blend band: across the last `band` of a cascade's range the result blends into the
// next one; the last cascade fades to unshadowed. One cascade to 10 m with band 0.5 under a
// roof: a shadowed plane point at view depth d keeps t = clamp((d − 5)/5, 0, 1) of the
// light. With band 0 the same points are dark up to 10 m.
TEST_F(ShadowTest, BlendBandFadesTheLastCascadeAndZeroDoesNot) {
    const std::vector<Box> roof = {{{-1.0f, 3.0f, -9.0f}, {4.0f, 0.2f, 14.0f}}};
    const auto eyes = eye_views(hmd(), looking_down());
    const StereoImages reference = render(shadow_scene(false, roof), StereoMode::TwoPass);
    for (float band : {0.5f, 0.0f}) {
        Scene scene = shadow_scene(true, roof);
        LightShadow& shadow = scene.lights[0].shadow;
        shadow.cascades = 1;
        shadow.resolution = 2048;
        shadow.distance = 10.0f;
        shadow.blend_band = band;
        const auto cascades = fit_cascades(eyes, kLightDirection, cascade_settings(scene.lights[0]));
        ASSERT_EQ(cascades.size(), 1u);
        const float far = cascades[0].split_far;
        ASSERT_NEAR(far, 10.0f, 1e-3f);
        const StereoImages images = render(scene, StereoMode::TwoPass);
        int judged = 0, wrong = 0;
        float worst = 0.0f;
        for (uint32_t row = 0; row < kSize; ++row)
            for (uint32_t col = 0; col < kSize; ++col) {
                const PlanePixel px = classify(eyes[0], col, row, roof);
                if (px.predicted != Predicted::Shadowed || px.view_depth < 5.5f || px.view_depth > 9.5f) continue;
                ++judged;
                const float ratio = pixel(images.hdr[0], col, row)[1] / pixel(reference.hdr[0], col, row)[1];
                const float expected = std::clamp((px.view_depth - (far - band * far)) / (band * far + 1e-9f), 0.0f, 1.0f);
                const float error = std::abs(ratio - (band > 0.0f ? expected : 0.0f));
                worst = std::max(worst, error);
                wrong += error > 0.03f;
            }
        EXPECT_GT(judged, 100) << "band " << band;
        EXPECT_EQ(wrong, 0) << "band " << band << ": shadowed pixels off the expected fade by > 0.03; worst " << worst;
    }
}

// A plane facing the light (the sun straight down): nothing separates the plane from its
// own depth in the map but the constant bias and the map's precision (no slope, so neither
// the normal offset nor the slope-scaled bias moves it), so even with both biases 0 every
// pixel of it is lit, in every cascade and at the finest resolution. The cascades' 16-bit
// depth rounds the stored depth by up to ½ step, which the shaders' kCascadeDepthQuantum
// covers (shaders/frame.glsl): without it whole cascades of the plane go dark.
TEST_F(ShadowTest, APlaneFacingTheLightIsLitInEveryCascadeWithoutBias) {
    const auto eyes = eye_views(hmd(), looking_down());
    for (const int resolution : {1024, 8192}) {
        SCOPED_TRACE("resolution " + std::to_string(resolution));
        Scene scene = shadow_scene(true, {});
        Light& sun = scene.lights[0];
        sun.direction = glm::vec3(0.0f, -1.0f, 0.0f);
        sun.shadow.resolution = resolution;
        sun.shadow.depth_bias = 0.0f;
        sun.shadow.normal_offset = 0.0f;
        sun.shadow.blend_band = 0.0f;
        Scene unshadowed = scene;
        unshadowed.lights[0].shadow.enabled = false;
        const auto cascades = fit_cascades(eyes, sun.direction, cascade_settings(sun));
        ASSERT_EQ(cascades.size(), 3u);
        const StereoImages images = render(scene, StereoMode::TwoPass);
        const StereoImages reference = render(unshadowed, StereoMode::TwoPass);
        for (int e = 0; e < 2; ++e) {
            int judged[3] = {0, 0, 0}, dark[3] = {0, 0, 0};
            for (uint32_t row = 0; row < kSize; ++row)
                for (uint32_t col = 0; col < kSize; ++col) {
                    const PlanePixel px = classify(eyes[e], col, row, {});
                    if (px.predicted != Predicted::Lit || px.view_depth > cascades[2].split_far) continue;
                    int c = 0;
                    while (c < 2 && px.view_depth > cascades[c].split_far) ++c;
                    ++judged[c];
                    const float unshadowed_value = pixel(reference.hdr[e], col, row)[1];
                    dark[c] += std::abs(pixel(images.hdr[e], col, row)[1] - unshadowed_value) > 0.02f * unshadowed_value;
                }
            for (int c = 0; c < 3; ++c) {
                EXPECT_GE(judged[c], 50) << "eye " << e << " cascade " << c;
                EXPECT_EQ(dark[c], 0) << "eye " << e << " cascade " << c << ": plane pixels darker than unshadowed (acne)";
            }
        }
    }
}

TEST_F(ShadowTest, NoShadowCastingLightMeansNoShadowPass) {
    RendererOptions options;
    options.distortion = false;
    const Scene without_scene = shadow_scene(false);  // the renderer keeps a reference
    StereoRenderer without(ctx(), hmd(), without_scene, options);
    const auto names = without.pass_names();
    EXPECT_EQ(std::count(names.begin(), names.end(), "shadow"), 0);
    const Scene lit = lit_boxes_scene();  // its sun casts no shadow
    StereoRenderer lit_renderer(ctx(), hmd(), lit, options);
    const auto lit_names = lit_renderer.pass_names();
    EXPECT_EQ(std::count(lit_names.begin(), lit_names.end(), "shadow"), 0);
    const Scene with_scene = shadow_scene(true);
    StereoRenderer with(ctx(), hmd(), with_scene, options);
    const auto with_names = with.pass_names();
    ASSERT_FALSE(with_names.empty());
    EXPECT_EQ(with_names.front(), "shadow");
}

}  // namespace
}  // namespace parallax::testing
