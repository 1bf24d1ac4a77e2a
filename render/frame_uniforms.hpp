#pragma once
// The per-frame uniform block shared by every pass (std140; mirrored in shaders/frame.glsl).
#include <cstdint>

#include <glm/glm.hpp>

namespace parallax {

constexpr uint32_t kMaxLights = 8;
constexpr uint32_t kMaxShadowCascades = 4;  // = kMaxCascades (render/shadow_cascades.hpp)

struct alignas(16) GpuEye {
    glm::mat4 view;
    glm::mat4 projection;
    glm::mat4 view_projection;
    glm::mat4 inverse_view_projection;
    glm::vec4 position;  // world, w unused
    glm::vec4 tan_fov;   // tan(angle_left), tan(angle_right), tan(angle_up), tan(angle_down)
};

struct alignas(16) GpuLight {
    glm::vec4 position_type;     // xyz world position, w: 0 directional, 1 point, 2 spot
    glm::vec4 direction_range;   // xyz direction the light travels, w range (0 = infinite)
    glm::vec4 color_intensity;   // rgb colour, w intensity (lux or candela)
    glm::vec4 cone;              // x cos(outer), y 1/max(cos(inner)-cos(outer), 1e-4)
};

// The cascades of the one shadowed directional light (docs/rendering.md, "Shadows").
// Layer (and matrix) set·count + c holds cascade c of set `set`: one set shared by both
// eyes, or — the comparison variant only — one set per eye.
struct alignas(16) GpuShadows {
    glm::mat4 cascades[2 * kMaxShadowCascades];  // world -> light clip (standard depth, uv = xy/2 + 1/2)
    glm::vec4 split_far;   // view depth where each cascade ends
    glm::vec4 texel[2];    // per set, world size of a texel per cascade (normal offset scales with it)
    glm::vec4 depth_per_metre[2];  // per set and cascade: light-clip depth units per metre along the light
    glm::vec4 sets;        // x: 1 shared by both eyes, 2 one set per eye
    glm::vec4 params;      // x cascade count (0: no shadows), y shadowed light index, z strength, w blend band
    glm::vec4 filtering;     // x depth bias in texels, y normal offset in texels, z PCF radius in texels, w resolution
};

// The one shadowed spot light's perspective map (docs/rendering.md, "Shadows"); the same
// for both eyes.
struct alignas(16) GpuSpotShadow {
    glm::mat4 view_projection;  // world -> light clip (standard depth, uv = xy/2 + 1/2)
    glm::vec4 position_near;    // xyz light position, w near plane (m along the axis)
    glm::vec4 direction_far;    // xyz unit axis, w far plane
    glm::vec4 params;           // x 1 = on (0: none), y shadowed light index, z strength, w texel size per metre of depth
    glm::vec4 filtering;        // x depth bias in texels, y normal offset in texels, z PCF radius in texels, w resolution
};

struct alignas(16) FrameUniforms {
    GpuEye eyes[2];
    glm::vec4 ambient;         // rgb: mean environment radiance (a constant environment's radiance)
    glm::vec4 background;      // rgb background, w: environment kind (0 none, 1 constant, 2 map, 3 sky)
    glm::vec4 environment;     // x intensity, y map layout (0 lat-long, 1 OpenEXR cube)
    glm::vec4 sun_direction;   // xyz toward the sun (analytic sky)
    glm::vec4 render_scale;    // xy: rendered sub-rectangle / full render image (uv scale)
    glm::vec4 distortion;      // x k1, y k2, z 1 = distort
    glm::vec4 chroma;          // rgb per-channel radial scale
    glm::mat4 timewarp[2];     // rotation: display-pose eye space -> render-pose eye space
    glm::uvec4 counts;         // x light count
    GpuLight lights[kMaxLights];
    GpuShadows shadows;
    GpuSpotShadow spot_shadow;
    // Each eye's view-projection one frame earlier (this frame's own on a first frame):
    // what motion blur measures the head's motion against (docs/rendering.md, "Depth of
    // field and motion blur").
    glm::mat4 previous_view_projection[2];
};

}  // namespace parallax
