// CPU tests of the spot-light shadow fit (render/spot_shadow.hpp): the map covers the
// outer cone with a margin at every depth, the depth range follows the range or the scene
// box, texel size grows linearly with depth, and vertical or degenerate lights stay finite.
#include <cmath>

#include "render/shadow_cascades.hpp"
#include "render/spot_shadow.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

bool finite(const glm::mat4& m) {
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r)
            if (!std::isfinite(m[c][r])) return false;
    return true;
}

Light spot(const glm::vec3& position, const glm::vec3& direction, float outer, float range = 0.0f) {
    Light l;
    l.type = Light::Type::Spot;
    l.position = position;
    l.direction = direction;
    l.outer_cone = outer;
    l.inner_cone = 0.5f * outer;
    l.range = range;
    return l;
}

// A point at depth `depth` along the axis, at `angle` from it, turned `turn` about it.
glm::vec3 cone_point(const Light& light, float angle, float turn, float depth) {
    const glm::mat3 basis = light_basis(light.direction);
    const float radial = depth * std::tan(angle);
    return light.position + basis[2] * depth + radial * (std::cos(turn) * basis[0] + std::sin(turn) * basis[1]);
}

glm::vec3 project(const SpotShadow& s, const glm::vec3& p) {
    const glm::vec4 clip = s.view_projection * glm::vec4(p, 1.0f);
    return glm::vec3(clip) / clip.w;
}

const SceneBox kRoom{{-5.0f, 0.0f, -5.0f}, {5.0f, 3.0f, 5.0f}};

TEST(SpotShadow, MapCoversTheOuterConeWithAMarginAtEveryDepth) {
    SpotShadowSettings settings;
    settings.resolution = 512;
    const glm::vec3 directions[] = {{0, -1, 0}, {0, 1, 0}, {0.3f, -1, 0.2f}, {1, 0, 0}, {0, 0, -1}};
    for (const glm::vec3& d : directions)
        for (float outer : {0.1f, 0.5f, 0.785f, 1.2f, 1.5f}) {
            const Light light = spot({0.5f, 2.5f, -0.5f}, glm::normalize(d), outer);
            const SpotShadow s = fit_spot_shadow(light, settings, kRoom);
            ASSERT_TRUE(finite(s.view_projection));
            const float covered = std::min(outer, kSpotShadowMaxHalfAngle);
            // PCF radius + normal offset + 1 texels stay inside the map at the rim.
            const float limit = outer >= kSpotShadowMaxHalfAngle ? 1.0f + 1e-4f  // capped: the rim is the edge
                                                                 : 1.0f - 2.0f * (1.0f + 1.5f + 1.0f) / 512.0f * 0.9f;
            for (float t : {0.0f, 0.25f, 0.5f, 0.75f, 1.0f})
                for (int k = 0; k < 16; ++k) {
                    const float depth = s.near + t * (s.far - s.near);
                    const glm::vec3 ndc = project(s, cone_point(light, covered, float(k) * 0.3927f, depth));
                    EXPECT_LE(std::max(std::abs(ndc.x), std::abs(ndc.y)), limit) << outer << " " << depth;
                    EXPECT_GE(ndc.z, -1e-4f);  // float rounding at the near plane
                    EXPECT_LE(ndc.z, 1.0f + 1e-4f);
                }
        }
}

TEST(SpotShadow, StraightUpDownAndZeroDirectionsAreFinite) {
    for (const glm::vec3& d : {glm::vec3(0, -1, 0), glm::vec3(0, 1, 0), glm::vec3(0.0f), glm::vec3(0, -1e-9f, 0)}) {
        const SpotShadow s = fit_spot_shadow(spot({0, 2, 0}, d, 0.6f), SpotShadowSettings{}, kRoom);
        EXPECT_TRUE(finite(s.view_projection));
        EXPECT_NEAR(glm::length(s.direction), 1.0f, 1e-5f);
        EXPECT_TRUE(std::isfinite(s.near) && std::isfinite(s.far) && s.near > 0.0f && s.near < s.far);
        const glm::vec3 on_axis = project(s, s.position + s.direction * (0.5f * (s.near + s.far)));
        EXPECT_NEAR(on_axis.x, 0.0f, 1e-4f);
        EXPECT_NEAR(on_axis.y, 0.0f, 1e-4f);
    }
}

TEST(SpotShadow, FarIsTheRangeElseTheSceneBox) {
    const SpotShadowSettings settings;
    const SpotShadow ranged = fit_spot_shadow(spot({0, 2.5f, 0}, {0, -1, 0}, 0.6f, 7.0f), settings, kRoom);
    EXPECT_FLOAT_EQ(ranged.far, 7.0f);
    // No range: every box point inside the cone lies between near and far.
    const Light light = spot({-4, 2.9f, -4}, glm::normalize(glm::vec3(1, -0.5f, 1)), 0.6f);
    const SpotShadow s = fit_spot_shadow(light, settings, kRoom);
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? kRoom.hi.x : kRoom.lo.x, (i & 2) ? kRoom.hi.y : kRoom.lo.y,
                          (i & 4) ? kRoom.hi.z : kRoom.lo.z);
        EXPECT_LE(glm::dot(c - light.position, s.direction), s.far);
    }
    EXPECT_LT(s.far, 2.0f * glm::length(kRoom.hi - kRoom.lo));
    EXPECT_GE(s.near, kSpotShadowMinNear);
    EXPECT_GE(s.near, s.far / kSpotShadowMaxDepthRatio);
    // No scene: the default far plane, still a valid range.
    const SpotShadow bare = fit_spot_shadow(light, settings, std::nullopt);
    EXPECT_FLOAT_EQ(bare.far, kSpotShadowDefaultFar);
}

TEST(SpotShadow, NearPlaneCutsNoCasterInsideTheCone) {
    // A light 4 m above a box: the near plane moves out toward the box, never past it.
    const SceneBox box{{-1, 0, -1}, {1, 1, 1}};
    const Light light = spot({0, 5, 0}, {0, -1, 0}, 0.7f);
    const SpotShadow s = fit_spot_shadow(light, SpotShadowSettings{}, box);
    EXPECT_GT(s.near, 1.0f);
    EXPECT_LE(s.near, 4.0f);
    for (int k = 0; k < 64; ++k) {
        // Points on the box's top face inside the cone.
        const glm::vec3 p(-1.0f + 2.0f * float(k % 8) / 7.0f, 1.0f, -1.0f + 2.0f * float(k / 8) / 7.0f);
        if (std::acos(glm::dot(glm::normalize(p - light.position), s.direction)) > s.half_angle) continue;
        EXPECT_GE(project(s, p).z, 0.0f);
    }
}

TEST(SpotShadow, TexelSizeGrowsLinearlyWithDepth) {
    SpotShadowSettings settings;
    settings.resolution = 1024;
    const Light light = spot({0, 3, 0}, glm::normalize(glm::vec3(0.2f, -1, 0.1f)), 0.5f);
    const SpotShadow s = fit_spot_shadow(light, settings, kRoom);
    const glm::vec3 right = light_basis(light.direction)[0];
    for (float depth : {0.5f, 1.0f, 2.5f}) {
        const glm::vec3 p = s.position + s.direction * depth;
        const glm::vec3 a = project(s, p), b = project(s, p + right * (depth * s.texel_per_metre));
        EXPECT_NEAR(glm::length(glm::vec2(b - a)) * 0.5f * 1024.0f, 1.0f, 1e-2f) << depth;  // one texel
    }
    // Standard depth: nearer along a ray is smaller.
    EXPECT_LT(project(s, s.position + s.direction * 1.0f).z, project(s, s.position + s.direction * 2.0f).z);
}

}  // namespace
}  // namespace parallax::testing
