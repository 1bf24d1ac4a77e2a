#include "render/scene/mesh_tangents.hpp"

#include <cmath>

namespace parallax {
namespace {

// Any unit vector perpendicular to n (n is unit).
glm::vec3 perpendicular(const glm::vec3& n) {
    const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    return glm::normalize(glm::cross(axis, n) == glm::vec3(0) ? glm::vec3(0, 0, 1) : glm::cross(axis, n));
}

glm::vec3 safe_normal(const glm::vec3& n) {
    const float len = glm::length(n);
    return (len > 1e-20f && std::isfinite(len)) ? n / len : glm::vec3(0, 1, 0);
}

}  // namespace

void unweld(std::vector<Vertex>& vertices, std::vector<uint32_t>& indices) {
    std::vector<Vertex> out;
    out.reserve(indices.size());
    for (uint32_t i : indices) out.push_back(vertices[i]);
    vertices = std::move(out);
    for (uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
}

void generate_flat_normals(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices) {
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        Vertex& a = vertices[indices[t]];
        Vertex& b = vertices[indices[t + 1]];
        Vertex& c = vertices[indices[t + 2]];
        const glm::vec3 n = safe_normal(glm::cross(b.position - a.position, c.position - a.position));
        a.normal = b.normal = c.normal = n;
    }
}

void generate_tangents(std::vector<Vertex>& vertices, const std::vector<uint32_t>& indices) {
    std::vector<glm::vec3> tan(vertices.size(), glm::vec3(0));
    std::vector<glm::vec3> bitan(vertices.size(), glm::vec3(0));
    for (size_t t = 0; t + 2 < indices.size(); t += 3) {
        const uint32_t i[3] = {indices[t], indices[t + 1], indices[t + 2]};
        const glm::vec3 e1 = vertices[i[1]].position - vertices[i[0]].position;
        const glm::vec3 e2 = vertices[i[2]].position - vertices[i[0]].position;
        const glm::vec2 d1 = vertices[i[1]].uv - vertices[i[0]].uv;
        const glm::vec2 d2 = vertices[i[2]].uv - vertices[i[0]].uv;
        const float det = d1.x * d2.y - d2.x * d1.y;
        if (std::abs(det) < 1e-20f || !std::isfinite(det)) continue;
        // Lengyel's per-triangle UV gradients; large triangles weigh more in the vertex sum.
        const float r = 1.0f / det;
        const glm::vec3 sdir = (e1 * d2.y - e2 * d1.y) * r;
        const glm::vec3 tdir = (e2 * d1.x - e1 * d2.x) * r;
        if (!std::isfinite(sdir.x + sdir.y + sdir.z + tdir.x + tdir.y + tdir.z)) continue;
        for (uint32_t v : i) {
            tan[v] += sdir;
            bitan[v] += tdir;
        }
    }
    for (size_t v = 0; v < vertices.size(); ++v) {
        const glm::vec3 n = safe_normal(vertices[v].normal);
        glm::vec3 t = tan[v] - n * glm::dot(n, tan[v]);
        const float len = glm::length(t);
        t = (len > 1e-12f && std::isfinite(len)) ? t / len : perpendicular(n);
        // glTF's bitangent, cross(n, t) * w, points toward decreasing v (glTF's v axis runs
        // down the image; MikkTSpace works with v up). Checked against the tangents that
        // NormalTangentMirrorTest ships.
        const float w = glm::dot(glm::cross(n, t), bitan[v]) > 0.0f ? -1.0f : 1.0f;
        vertices[v].tangent = glm::vec4(t, w);
    }
}

}  // namespace parallax
