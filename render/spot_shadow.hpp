#pragma once
// The single perspective shadow map of the first shadow-casting spot light. It depends on
// the light and the scene's bounds only — not on the eyes — so one fit per frame serves
// both eyes. Plain math, no Vulkan: the renderer uploads the matrix, the tests check it.
//
// Conventions (docs/rendering.md, "Shadows"): view from the light position along its
// direction (light_basis(), so a spot pointing straight up or down is no special case);
// perspective with *standard* depth (0 at the near plane, 1 at the far plane), NDC xy in
// [-1, 1] mapping straight to uv = ndc * 0.5 + 0.5, as for the cascades.
#include <cstdint>
#include <optional>

#include <glm/glm.hpp>

#include "render/scene/scene.hpp"

namespace parallax {

// Beyond about 80° a square perspective map spends almost all its texels at the rim: the
// map stops there and the outermost ring of a wider cone is unshadowed.
constexpr float kSpotShadowMaxHalfAngle = 1.3963f;
// The near plane is never closer than 1 cm nor closer than far / 1000, so that depth
// precision holds (see spot_depth_range()).
constexpr float kSpotShadowMinNear = 0.01f;
constexpr float kSpotShadowMaxDepthRatio = 1000.0f;
// Far plane of an unbounded light (no range) in a scene without geometry.
constexpr float kSpotShadowDefaultFar = 100.0f;

struct SpotShadowSettings {
    uint32_t resolution = 2048;  // texels per side
    // Read by the shader: bias and normal offset in texels at the shaded point's depth
    // (so they grow with distance from the light), a (2·pcf_radius + 1)² PCF kernel.
    float depth_bias = 1.0f;
    float normal_offset = 1.5f;
    int pcf_radius = 1;
};

struct SceneBox {
    glm::vec3 lo{0.0f}, hi{0.0f};
};

struct SpotShadow {
    glm::vec3 position{0.0f};
    glm::vec3 direction{0.0f, -1.0f, 0.0f};  // unit, the way the light travels
    float half_angle = 0.0f;                 // of the (square) map, outer cone plus a margin
    float near = kSpotShadowMinNear, far = kSpotShadowDefaultFar;  // along the direction, m
    float texel_per_metre = 0.0f;            // world size of a texel per metre of depth
    glm::mat4 view_projection{1.0f};         // world -> light clip
};

// Half angle of the map: the outer cone (at most kSpotShadowMaxHalfAngle) widened by a few
// texels, so PCF taps and normal-offset lookups at the cone's rim stay inside the map.
float spot_shadow_half_angle(float outer_cone, const SpotShadowSettings& settings);

// Near and far planes along the light's axis: far is the light's range if it has one,
// else the farthest depth of the scene box; near is the box's distance (scaled by the
// cone's cosine, so no caster inside the cone is cut), at least kSpotShadowMinNear and
// far / kSpotShadowMaxDepthRatio, and at most far / 2.
glm::vec2 spot_depth_range(const Light& light, const glm::vec3& direction, float half_angle,
                           const std::optional<SceneBox>& scene);

SpotShadow fit_spot_shadow(const Light& light, const SpotShadowSettings& settings, const std::optional<SceneBox>& scene);

}  // namespace parallax
