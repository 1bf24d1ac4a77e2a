#include "render/scene/gltf_mesh.hpp"

#include <limits>

#include "render/scene/gltf_accessor.hpp"
#include "render/scene/mesh_tangents.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& pointer, const std::string& problem) {
    throw InputError(source + ": " + pointer + ": " + problem);
}

int attribute(const tinygltf::Primitive& p, const char* name) {
    const auto it = p.attributes.find(name);
    return it == p.attributes.end() ? -1 : it->second;
}

// Strips and fans become lists so the renderer needs one topology.
std::vector<uint32_t> to_triangle_list(const std::vector<uint32_t>& in, int mode) {
    if (mode == TINYGLTF_MODE_TRIANGLES) return in;
    std::vector<uint32_t> out;
    for (size_t i = 2; i < in.size(); ++i) {
        if (mode == TINYGLTF_MODE_TRIANGLE_STRIP) {
            // Every other triangle flips its winding to keep a consistent front face.
            if (i % 2 == 0) out.insert(out.end(), {in[i - 2], in[i - 1], in[i]});
            else out.insert(out.end(), {in[i - 1], in[i - 2], in[i]});
        } else {
            out.insert(out.end(), {in[0], in[i - 1], in[i]});
        }
    }
    return out;
}

std::vector<uint32_t> read_indices(const tinygltf::Model& model, const tinygltf::Primitive& p, size_t vertex_count,
                                   const std::string& source, const std::string& pointer) {
    std::vector<uint32_t> indices;
    if (p.indices < 0) {
        indices.resize(vertex_count);
        for (size_t i = 0; i < vertex_count; ++i) indices[i] = uint32_t(i);
        return indices;
    }
    const std::vector<double> raw = read_accessor_raw(model, p.indices, source);
    indices.reserve(raw.size());
    for (double v : raw) {
        if (v >= double(vertex_count)) {
            fail(source, pointer + "/indices", "index " + std::to_string(uint64_t(v)) + " exceeds the vertex count " + std::to_string(vertex_count));
        }
        indices.push_back(uint32_t(v));
    }
    return indices;
}

template <int N>
void copy_attribute(const std::vector<float>& data, std::vector<Vertex>& vertices, glm::vec<N, float>& (*field)(Vertex&)) {
    if (data.size() < vertices.size() * N) throw InputError("glTF attribute has fewer elements than POSITION");
    for (size_t i = 0; i < vertices.size(); ++i) {
        glm::vec<N, float>& dst = field(vertices[i]);
        for (int c = 0; c < N; ++c) dst[c] = data[i * N + size_t(c)];
    }
}

}  // namespace

int append_gltf_primitive(const tinygltf::Model& model, const tinygltf::Primitive& p, Scene& scene,
                          const std::string& source, const std::string& pointer) {
    const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
    if (mode != TINYGLTF_MODE_TRIANGLES && mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN) return -1;
    const int position = attribute(p, "POSITION");
    if (position < 0) return -1;

    const std::vector<float> positions = read_accessor_floats(model, position, source);
    const size_t count = positions.size() / 3;
    std::vector<Vertex> vertices(count);
    copy_attribute<3>(positions, vertices, +[](Vertex& v) -> glm::vec3& { return v.position; });
    const int normal = attribute(p, "NORMAL"), tangent = attribute(p, "TANGENT"), uv = attribute(p, "TEXCOORD_0");
    if (normal >= 0) copy_attribute<3>(read_accessor_floats(model, normal, source), vertices, +[](Vertex& v) -> glm::vec3& { return v.normal; });
    if (tangent >= 0) copy_attribute<4>(read_accessor_floats(model, tangent, source), vertices, +[](Vertex& v) -> glm::vec4& { return v.tangent; });
    if (uv >= 0) copy_attribute<2>(read_accessor_floats(model, uv, source), vertices, +[](Vertex& v) -> glm::vec2& { return v.uv; });

    std::vector<uint32_t> indices = read_indices(model, p, count, source, pointer);
    if (mode == TINYGLTF_MODE_TRIANGLES && indices.size() % 3 != 0) {
        fail(source, pointer, "triangle list with " + std::to_string(indices.size()) + " indices (not a multiple of 3)");
    }
    indices = to_triangle_list(indices, mode);
    if (indices.empty()) return -1;

    if (normal < 0) {
        // glTF: without normals, flat shading; each triangle needs its own vertices.
        unweld(vertices, indices);
        generate_flat_normals(vertices, indices);
    }
    if (tangent < 0) generate_tangents(vertices, indices);

    if (scene.vertices.size() + vertices.size() > size_t(std::numeric_limits<int32_t>::max()) ||
        scene.indices.size() + indices.size() > size_t(std::numeric_limits<uint32_t>::max())) {
        fail(source, pointer, "scene exceeds 2^31 vertices");
    }
    Primitive prim;
    prim.first_index = uint32_t(scene.indices.size());
    prim.index_count = uint32_t(indices.size());
    prim.vertex_offset = int32_t(scene.vertices.size());
    prim.material = p.material;
    prim.bounds_min = prim.bounds_max = vertices.front().position;
    for (const Vertex& v : vertices) {
        prim.bounds_min = glm::min(prim.bounds_min, v.position);
        prim.bounds_max = glm::max(prim.bounds_max, v.position);
    }
    scene.vertices.insert(scene.vertices.end(), vertices.begin(), vertices.end());
    scene.indices.insert(scene.indices.end(), indices.begin(), indices.end());
    scene.primitives.push_back(prim);
    return int(scene.primitives.size() - 1);
}

}  // namespace parallax
