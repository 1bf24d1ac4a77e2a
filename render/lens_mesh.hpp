#pragma once
// The lens-distortion mesh (docs/rendering.md, "Lens mesh"): a static per-eye grid over the
// panel whose vertices carry, per colour channel, the tangent-space direction of the eye
// image that the headset's k1/k2/chroma model puts there — the same formula as the
// per-pixel reference (shaders/distortion.frag), evaluated at the vertices only. The GPU
// rotates those directions by the timewarp and interpolates them; this file also measures
// how far that interpolation lands from the exact formula, per panel pixel.
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/hmd/hmd_profile.hpp"

namespace parallax {

// Cells per axis of each eye's grid on the built-in headsets: the smallest on
// lens_mesh_density_ladder() whose error (measure_lens_mesh_error) is at most
// kLensMeshMaxErrorPx on every one of them (tests/render/lens_mesh_test.cpp checks it;
// `parallax hmd show NAME --lens-mesh` prints it). RendererOptions::lens_mesh_cells 0 asks
// for the headset's own (lens_mesh_cells_for).
constexpr uint32_t kDefaultLensMeshCells = 64;
constexpr double kLensMeshMaxErrorPx = 0.1;
// The densities `hmd show --lens-mesh` measures and the default is chosen from.
std::vector<uint32_t> lens_mesh_density_ladder();

// The eye image's extent in tangent space (x right, y up, on the plane z = -1).
struct TangentRect {
    float left, right, up, down;
    static TangentRect of(const EyeFov& fov);
    bool contains(glm::vec2 s) const { return s.x >= left && s.x <= right && s.y <= up && s.y >= down; }
};

// Where channel c (0 R, 1 G, 2 B) of the panel point at tangent position t samples the
// eye image: t · (1 + k1 r² + k2 r⁴) · chroma[c] (shaders/distortion.frag).
glm::dvec2 lens_source(const LensDistortion& lens, glm::dvec2 t, int channel);
// g = 1 + k1 r² + k2 r⁴ at t.
double lens_gain(const LensDistortion& lens, glm::dvec2 t);
// Inside the lens: where the model still maps outward (d/dr of r·(1 + k1 r² + k2 r⁴) > 0).
// Beyond that radius a lens with negative coefficients folds the image over itself.
bool inside_lens(const LensDistortion& lens, glm::dvec2 t);

// Channel c's direction in the display pose is (tangent, depth[c]): the formula's source
// t·g·chroma[c] (g = 1 + k1 r² + k2 r⁴) scaled by 1/(g·chroma[c]), which is the same
// direction. The scale is free (a direction is projective, and the rotation is linear in
// it), and this one makes x and y the panel tangent itself, exactly linear across a
// triangle: only the slowly varying 1/(g·chroma) is interpolated, about ten times less
// error than interpolating (source, -1) (docs/rendering.md, "Lens mesh").
struct LensMeshVertex {
    glm::vec2 panel;       // panel uv: (0, 0) the top-left corner, (1, 1) the bottom-right
    glm::vec2 tangent;     // the panel point's tangent position t (x right, y up)
    glm::vec3 depth;       // per channel: -1 / (g · chroma[c])
    float eye;             // 0 or 1: the multiview draw collapses the other eye's vertices
};
static_assert(sizeof(LensMeshVertex) == 32);

// The vertex's direction for channel c, and where it lands on the plane z = -1.
inline glm::dvec3 vertex_direction(const LensMeshVertex& v, int c) {
    return {v.tangent.x, v.tangent.y, v.depth[c]};
}

struct LensMeshEye {
    uint32_t first_index = 0;
    uint32_t index_count = 0;
};

struct LensMesh {
    uint32_t cells = 0;                    // per axis, per eye
    std::vector<LensMeshVertex> vertices;  // eye 0's (cells + 1)² grid, then eye 1's
    std::vector<uint32_t> indices;         // eye 0's emitted triangles, then eye 1's
    std::array<LensMeshEye, 2> eyes{};
    // Per eye, per cell (row-major), per half (0: below the diagonal from the top-left
    // corner to the bottom-right one, 1: above it): whether the triangle is emitted.
    std::array<std::vector<uint8_t>, 2> emitted;
};

// A vertex is kept when some channel lands inside the lens and the eye image; a triangle
// is emitted when any of its vertices is kept or the lit region crosses one of its edges
// (sampled once per panel pixel), so panel pixels outside are never shaded and no lit one
// is missed. Throws std::invalid_argument for cells 0.
LensMesh build_lens_mesh(const HmdProfile& hmd, uint32_t cells);

struct LensMeshError {
    uint32_t cells = 0;
    std::array<double, 3> max_px{};  // per channel, panel pixels
    std::array<double, 3> p99_px{};
    uint64_t lit_pixels = 0;         // panel pixels some channel of which the formula lights
    uint64_t uncovered_lit_pixels = 0;  // of those, pixels no emitted triangle covers
    uint64_t panel_pixels = 0;       // both eyes
    uint64_t triangles = 0;          // emitted, both eyes
    double worst_px() const;         // the largest max over the channels
};

// For every panel pixel centre lit by a channel (its source inside the lens and the eye
// image): the distance on the panel between where the mesh and where the formula put the
// same image point, in panel pixels (the interpolated source's offset mapped back through
// the formula's Jacobian). The mesh is interpolated as the rasterizer does it, per triangle.
LensMeshError measure_lens_mesh_error(const HmdProfile& hmd, const LensMesh& mesh);

// The smallest density on lens_mesh_density_ladder() whose measured error is at most
// kLensMeshMaxErrorPx on this headset (the ladder's top if none is): RendererOptions::
// lens_mesh_cells 0, `--lens-mesh-cells 0`. A coarser panel or a milder lens needs fewer
// cells, and on lavapipe the mesh's triangles are much of its cost on a small panel
// (docs/rendering.md, "Lens mesh"). The error falls as 1/cells², so a 16-cell
// measure predicts the rung; measuring confirms it, steps up while it does not hold, and
// measures the rung below only where the prediction puts that one within 25 % of the limit.
uint32_t lens_mesh_cells_for(const HmdProfile& hmd);

}  // namespace parallax
