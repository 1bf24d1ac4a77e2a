#include "render/spot_shadow.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "render/shadow_cascades.hpp"

namespace parallax {
namespace {

// Farthest depth along `direction` of any point of the box: a linear function peaks at a corner.
float farthest_depth(const SceneBox& box, const glm::vec3& origin, const glm::vec3& direction) {
    float far = -INFINITY;
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 c((i & 1) ? box.hi.x : box.lo.x, (i & 2) ? box.hi.y : box.lo.y, (i & 4) ? box.hi.z : box.lo.z);
        far = std::max(far, glm::dot(c - origin, direction));
    }
    return far;
}

float distance_to_box(const SceneBox& box, const glm::vec3& p) {
    return glm::length(glm::max(glm::max(box.lo - p, p - box.hi), glm::vec3(0.0f)));
}

}  // namespace

float spot_shadow_half_angle(float outer_cone, const SpotShadowSettings& settings) {
    const float cone = std::clamp(std::isfinite(outer_cone) ? outer_cone : 0.0f, 1e-3f, kSpotShadowMaxHalfAngle);
    const float resolution = float(std::max(1u, settings.resolution));
    const float margin_texels = float(std::max(0, settings.pcf_radius)) + std::max(0.0f, settings.normal_offset) + 1.0f;
    // The cone's rim sits margin_texels inside the map's edge.
    const float widen = 1.0f + 2.0f * margin_texels / resolution;
    return std::min(std::atan(std::tan(cone) * widen), kSpotShadowMaxHalfAngle);
}

glm::vec2 spot_depth_range(const Light& light, const glm::vec3& direction, float half_angle,
                           const std::optional<SceneBox>& scene) {
    float far = kSpotShadowDefaultFar;
    if (light.range > 0.0f && std::isfinite(light.range)) {
        far = light.range;  // the light reaches no farther (KHR_lights_punctual window)
    } else if (scene) {
        // A little beyond the box, so its far faces are not clipped by rounding.
        far = farthest_depth(*scene, light.position, direction) * 1.01f + kSpotShadowMinNear;
    }
    far = std::max(far, 2.0f * kSpotShadowMinNear);  // a scene behind the light: nothing to shadow
    float near = std::max(kSpotShadowMinNear, far / kSpotShadowMaxDepthRatio);
    if (scene) {
        // A caster inside the cone at distance r from the light has depth ≥ r·cos(half angle).
        near = std::max(near, 0.99f * distance_to_box(*scene, light.position) * std::cos(half_angle));
    }
    return {std::min(near, 0.5f * far), far};
}

SpotShadow fit_spot_shadow(const Light& light, const SpotShadowSettings& settings, const std::optional<SceneBox>& scene) {
    SpotShadow s;
    const glm::mat3 basis = light_basis(light.direction);  // handles zero and vertical directions
    s.position = light.position;
    s.direction = basis[2];
    s.half_angle = spot_shadow_half_angle(light.outer_cone, settings);
    const glm::vec2 range = spot_depth_range(light, s.direction, s.half_angle, scene);
    s.near = range.x;
    s.far = range.y;
    s.texel_per_metre = 2.0f * std::tan(s.half_angle) / float(std::max(1u, settings.resolution));
    const glm::mat4 view = glm::lookAt(s.position, s.position + s.direction, basis[1]);
    s.view_projection = glm::perspectiveRH_ZO(2.0f * s.half_angle, 1.0f, s.near, s.far) * view;
    return s;
}

}  // namespace parallax
