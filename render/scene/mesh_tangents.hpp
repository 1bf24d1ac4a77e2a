#pragma once
// Shading frames for meshes that do not carry them. glTF says: no normals -> flat
// normals; no tangents -> derive them from the UVs (MikkTSpace is the reference; this is
// the same per-triangle construction, accumulated per vertex and orthogonalised).
#include <cstdint>
#include <vector>

#include "render/scene/scene.hpp"

namespace parallax {

// Gives each triangle its own three vertices (so it can have its own normal) and
// rewrites `indices` to 0, 1, 2, ...
void unweld(std::vector<Vertex>& vertices, std::vector<uint32_t>& indices);

// Flat normals for an unwelded list: each vertex gets its triangle's face normal.
void generate_flat_normals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);

// Per-vertex tangents from UV gradients, Gram-Schmidt against the normal, with the
// bitangent sign in w (glTF convention: bitangent = cross(n, t) * w points toward -v). Vertices whose UVs are
// degenerate get any unit tangent perpendicular to the normal.
void generate_tangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices);

}  // namespace parallax
