#pragma once
// Unit shapes for the built-in scene, with normals, UVs and tangents, counter-clockwise
// front faces (glTF's convention). Instances scale and place them.
#include <cstdint>
#include <vector>

#include "render/scene/scene.hpp"

namespace parallax {

struct MeshData {
    std::vector<Vertex> vertices;
    std::vector<uint32_t> indices;
};

MeshData make_box();                                   // [-0.5, 0.5]^3
MeshData make_sphere(int segments, int rings);         // radius 0.5
MeshData make_cylinder(int segments);                  // radius 0.5, y in [0, 1], capped
MeshData make_grid(int cells);                         // [-0.5, 0.5]^2 in XZ, facing +Y

}  // namespace parallax
