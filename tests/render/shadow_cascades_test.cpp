// CPU tests of the cascade fitting (render/shadow_cascades.hpp): split schemes, coverage of
// both eyes' frusta, texel snapping, and extreme inputs.
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "render/shadow_cascades.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

HmdProfile test_hmd() {
    const EyeFov left{-0.9f, 0.7f, 0.8f, -0.8f}, right{-0.7f, 0.9f, 0.8f, -0.8f};
    return small_hmd(64, 64, left, right);
}

Pose head_at(const glm::dvec3& position, const glm::dquat& orientation = glm::dquat(1, 0, 0, 0)) {
    Pose p;
    p.position = position;
    p.orientation = orientation;
    return p;
}

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

TEST(ShadowCascades, LambdaZeroIsUniformAndOneIsLogarithmic) {
    const auto uniform = cascade_splits(1.0f, 101.0f, 4, 0.0f);
    ASSERT_EQ(uniform.size(), 5u);
    for (int i = 0; i <= 4; ++i) EXPECT_NEAR(uniform[i], 1.0f + 25.0f * i, 1e-4f);
    const auto logarithmic = cascade_splits(0.1f, 1000.0f, 4, 1.0f);
    for (int i = 0; i <= 4; ++i) EXPECT_NEAR(logarithmic[i], 0.1f * std::pow(10.0f, float(i)), 1e-3f * logarithmic[i]);
    const auto blend = cascade_splits(0.1f, 1000.0f, 4, 0.5f);
    for (int i = 0; i <= 4; ++i)
        EXPECT_NEAR(blend[i], 0.5f * logarithmic[i] + 0.5f * (0.1f + 999.9f * i / 4.0f), 1e-2f);
}

TEST(ShadowCascades, EverySliceCornerOfBothEyesIsInsideItsSphere) {
    const HmdProfile hmd = test_hmd();
    const glm::dquat turned = glm::angleAxis(0.7, glm::dvec3(0, 1, 0)) * glm::angleAxis(-0.3, glm::dvec3(1, 0, 0));
    const auto eyes = eye_views(hmd, head_at({1.0, 1.6, -2.0}, turned));
    CascadeSettings settings;
    settings.cascades = 4;
    const auto cascades = fit_cascades(eyes, glm::vec3(0.3f, -1.0f, 0.2f), settings);
    ASSERT_EQ(cascades.size(), 4u);
    for (const Cascade& c : cascades)
        for (const EyeView& eye : eyes)
            for (const glm::vec3& corner : frustum_slice_corners(eye, c.split_near, c.split_far)) {
                // The snapped centre moves by at most half a texel diagonal: still inside.
                EXPECT_LE(glm::length(corner - c.centre), c.radius + c.texel) << c.split_far;
                const glm::vec4 clip = c.view_projection * glm::vec4(corner, 1.0f);
                EXPECT_LE(std::abs(clip.x), 1.0f + 1e-4f);
                EXPECT_LE(std::abs(clip.y), 1.0f + 1e-4f);
                EXPECT_GE(clip.z, 0.0f);
                EXPECT_LE(clip.z, 1.0f);
            }
}

TEST(ShadowCascades, RadiusIsConstantUnderHeadRotation) {
    const HmdProfile hmd = test_hmd();
    CascadeSettings settings;
    const glm::vec3 light(0.3f, -1.0f, 0.2f);
    const auto a = fit_cascades(eye_views(hmd, head_at({0, 1.6, 0})), light, settings);
    const auto b = fit_cascades(
        eye_views(hmd, head_at({0, 1.6, 0}, glm::angleAxis(0.4, glm::normalize(glm::dvec3(1, 2, 0))))), light,
        settings);
    for (size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i].radius, b[i].radius);
}

TEST(ShadowCascades, SmallHeadTranslationMovesTheOriginByWholeTexels) {
    const HmdProfile hmd = test_hmd();
    CascadeSettings settings;
    settings.resolution = 1024;
    const glm::vec3 light(0.3f, -1.0f, 0.2f);
    const auto a = fit_cascades(eye_views(hmd, head_at({0, 1.6, 0})), light, settings);
    const auto b = fit_cascades(eye_views(hmd, head_at({0.0137, 1.6021, -0.0093})), light, settings);
    for (size_t i = 0; i < a.size(); ++i) {
        ASSERT_EQ(a[i].texel, b[i].texel);
        const glm::vec2 steps = (b[i].origin_light - a[i].origin_light) / a[i].texel;
        EXPECT_NEAR(steps.x, std::round(steps.x), 1e-2f);
        EXPECT_NEAR(steps.y, std::round(steps.y), 1e-2f);
        // And the projection agrees: the world origin lands on a texel corner in both.
        for (const Cascade* c : {&a[i], &b[i]}) {
            const glm::vec4 clip = c->view_projection * glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
            const float texels = (clip.x * 0.5f + 0.5f) * settings.resolution;
            EXPECT_NEAR(texels, std::round(texels), 2e-2f);
        }
    }
}

TEST(ShadowCascades, ExtremeNearFarRatiosGiveFiniteOrderedCascades) {
    const auto eyes = eye_views(test_hmd(), head_at({0, 1.6, 0}));
    for (const auto& [near, far] : {std::pair{1.0f, 10.0f}, {0.01f, 1e4f}, {1e-3f, 1e3f}, {0.1f, 1e5f}}) {
        CascadeSettings settings;
        settings.cascades = 4;
        settings.near = near;
        settings.distance = far;
        const auto cascades = fit_cascades(eyes, glm::vec3(0.3f, -1.0f, 0.2f), settings);
        float previous = near;
        for (const Cascade& c : cascades) {
            EXPECT_TRUE(finite(c.view_projection)) << near << ":" << far;
            EXPECT_TRUE(std::isfinite(c.radius) && c.radius > 0.0f);
            EXPECT_GT(c.split_far, c.split_near);
            EXPECT_FLOAT_EQ(c.split_near, previous);
            previous = c.split_far;
        }
        EXPECT_FLOAT_EQ(previous, far);
    }
}

TEST(ShadowCascades, LightParallelToTheViewOrVerticalOrZeroIsFinite) {
    const auto eyes = eye_views(test_hmd(), head_at({0, 1.6, 0}));  // looking down -Z
    for (const glm::vec3& light : {glm::vec3(0, 0, -1), glm::vec3(0, 0, 1), glm::vec3(0, -1, 0), glm::vec3(0, 1, 0),
                                   glm::vec3(0.0f)}) {
        const auto cascades = fit_cascades(eyes, light, CascadeSettings{});
        for (const Cascade& c : cascades) {
            EXPECT_TRUE(finite(c.view_projection));
            for (const glm::vec3& corner : frustum_slice_corners(eyes[0], c.split_near, c.split_far)) {
                const glm::vec4 clip = c.view_projection * glm::vec4(corner, 1.0f);
                EXPECT_LE(std::abs(clip.x), 1.0f + 1e-4f);
                EXPECT_LE(std::abs(clip.y), 1.0f + 1e-4f);
            }
        }
    }
}

}  // namespace
}  // namespace parallax::testing
