#pragma once
// Cascaded shadow maps for one directional light, fitted once per frame to the union of
// both eye frusta (one cascade set for both eyes: the shadow cost does not double in
// stereo). Plain math, no Vulkan: the renderer uploads the matrices, the tests check them.
//
// Conventions (docs/rendering.md, "Shadows"):
// - view depth is the distance along the head's forward axis; both eyes share the head's
//   orientation, so a world point has the same view depth in both eyes and both eyes pick
//   the same cascade for it;
// - each cascade is an orthographic light projection with *standard* depth (0 toward the
//   light, 1 away; orthographic depth is linear, so reverse-Z would buy nothing), NDC xy
//   in [-1, 1] mapping straight to texture uv = ndc * 0.5 + 0.5 (no flip on either side).
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "render/stereo_views.hpp"

namespace parallax {

constexpr int kMaxCascades = 4;

struct CascadeSettings {
    int cascades = 3;            // 1..kMaxCascades
    uint32_t resolution = 2048;  // texels per side of every cascade
    float lambda = 0.75f;        // practical split: 0 uniform, 1 logarithmic
    float near = kNearPlane;     // view depth where cascade 0 starts
    float distance = 40.0f;      // view depth where the last cascade ends (no shadows beyond)
    // Casters up to this far beyond a cascade's sphere toward the light still cast into it.
    float caster_distance = 100.0f;
    // Fraction of a cascade's depth range, at its far end, where the shader blends into the
    // next cascade; each cascade after the first is fitted to include its predecessor's band.
    float blend_band = 0.1f;
    // Filtering, read by the shader: bias and normal offset in texels of the cascade (so they
    // scale with its footprint), a (2·pcf_radius + 1)² PCF kernel.
    float depth_bias = 1.0f;
    float normal_offset = 1.5f;
    int pcf_radius = 1;
};

struct Cascade {
    float split_near = 0.0f, split_far = 0.0f;  // view-depth range it serves
    glm::vec3 centre{0.0f};                     // bounding-sphere centre after snapping, world
    float radius = 0.0f;                        // bounding-sphere radius (quantised)
    glm::vec2 origin_light{0.0f};               // snapped centre in light-plane coordinates
    float texel = 0.0f;                         // world size of one shadow-map texel
    glm::mat4 view_projection{1.0f};            // world -> light clip
};

// count + 1 split depths from near to far: λ·log + (1−λ)·uniform (the practical scheme).
std::vector<float> cascade_splits(float near, float far, int count, float lambda);

// The 8 world-space corners of one eye's frustum between view depths `near` and `far`.
std::array<glm::vec3, 8> frustum_slice_corners(const EyeView& eye, float near, float far);

// The orthonormal light basis (right, up, forward = the way the light travels). Depends
// on the light only, so the cascades' texel grids do not turn with the head; a zero or
// vertical direction is handled (no NaN).
glm::mat3 light_basis(const glm::vec3& light_direction);

// One cascade from the 16 corners of both eyes' slices: bounding sphere (centroid, max
// distance, radius rounded up so it is constant under head rotation), centre snapped to
// whole texels in the light plane, orthographic projection around it.
Cascade fit_cascade(const std::array<EyeView, 2>& eyes, float split_near, float split_far,
                    const glm::vec3& light_direction, const CascadeSettings& settings);

std::vector<Cascade> fit_cascades(const std::array<EyeView, 2>& eyes, const glm::vec3& light_direction,
                                  const CascadeSettings& settings);

}  // namespace parallax
