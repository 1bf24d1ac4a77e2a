#include "render/scene/procedural_mesh.hpp"

#include <cmath>

namespace parallax {
namespace {

constexpr float kPi = 3.14159265358979f;

// A quad grid on the plane through `origin` spanned by u and v (n = u x v faces out).
void add_patch(MeshData& m, glm::vec3 origin, glm::vec3 u, glm::vec3 v, int cells) {
    const uint32_t base = uint32_t(m.vertices.size());
    const glm::vec3 n = glm::normalize(glm::cross(u, v));
    for (int j = 0; j <= cells; ++j) {
        for (int i = 0; i <= cells; ++i) {
            const float s = float(i) / float(cells), t = float(j) / float(cells);
            Vertex vert;
            vert.position = origin + u * s + v * t;
            vert.normal = n;
            vert.tangent = glm::vec4(glm::normalize(u), 1.0f);
            vert.uv = glm::vec2(s, 1.0f - t);  // glTF UVs: v grows downward
            m.vertices.push_back(vert);
        }
    }
    const uint32_t row = uint32_t(cells + 1);
    for (uint32_t j = 0; j < uint32_t(cells); ++j) {
        for (uint32_t i = 0; i < uint32_t(cells); ++i) {
            const uint32_t a = base + j * row + i;
            m.indices.insert(m.indices.end(), {a, a + 1, a + row + 1, a, a + row + 1, a + row});
        }
    }
}

}  // namespace

MeshData make_box() {
    MeshData m;
    const glm::vec3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
    add_patch(m, {-0.5f, -0.5f, 0.5f}, x, y, 1);    // +Z
    add_patch(m, {0.5f, -0.5f, -0.5f}, -x, y, 1);   // -Z
    add_patch(m, {0.5f, -0.5f, 0.5f}, -z, y, 1);    // +X
    add_patch(m, {-0.5f, -0.5f, -0.5f}, z, y, 1);   // -X
    add_patch(m, {-0.5f, 0.5f, 0.5f}, x, -z, 1);    // +Y
    add_patch(m, {-0.5f, -0.5f, -0.5f}, x, z, 1);   // -Y
    return m;
}

MeshData make_grid(int cells) {
    MeshData m;
    add_patch(m, {-0.5f, 0.0f, 0.5f}, {1, 0, 0}, {0, 0, -1}, cells);
    return m;
}

MeshData make_sphere(int segments, int rings) {
    MeshData m;
    for (int r = 0; r <= rings; ++r) {
        const float theta = kPi * float(r) / float(rings);  // 0 at the north pole
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * kPi * float(s) / float(segments);
            const glm::vec3 n(std::sin(theta) * std::cos(phi), std::cos(theta), -std::sin(theta) * std::sin(phi));
            Vertex v;
            v.position = 0.5f * n;
            v.normal = n;
            v.tangent = glm::vec4(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f);  // d(position)/d(phi)
            v.uv = glm::vec2(float(s) / float(segments), float(r) / float(rings));
            m.vertices.push_back(v);
        }
    }
    const uint32_t row = uint32_t(segments + 1);
    for (uint32_t r = 0; r < uint32_t(rings); ++r) {
        for (uint32_t s = 0; s < uint32_t(segments); ++s) {
            const uint32_t a = r * row + s;
            if (r != 0) m.indices.insert(m.indices.end(), {a, a + row, a + 1});
            if (r + 1 != uint32_t(rings)) m.indices.insert(m.indices.end(), {a + 1, a + row, a + row + 1});
        }
    }
    return m;
}

MeshData make_cylinder(int segments) {
    MeshData m;
    for (int s = 0; s <= segments; ++s) {
        const float phi = 2.0f * kPi * float(s) / float(segments);
        const glm::vec3 n(std::cos(phi), 0.0f, -std::sin(phi));
        for (int k = 0; k <= 1; ++k) {
            Vertex v;
            v.position = glm::vec3(0.5f * n.x, float(k), 0.5f * n.z);
            v.normal = n;
            v.tangent = glm::vec4(-std::sin(phi), 0.0f, -std::cos(phi), 1.0f);
            v.uv = glm::vec2(float(s) / float(segments), 1.0f - float(k));
            m.vertices.push_back(v);
        }
    }
    for (uint32_t s = 0; s < uint32_t(segments); ++s) {
        const uint32_t a = s * 2;
        m.indices.insert(m.indices.end(), {a, a + 2, a + 3, a, a + 3, a + 1});
    }
    for (int k = 0; k <= 1; ++k) {
        const uint32_t center = uint32_t(m.vertices.size());
        const glm::vec3 n(0.0f, k ? 1.0f : -1.0f, 0.0f);
        Vertex c;
        c.position = glm::vec3(0.0f, float(k), 0.0f);
        c.normal = n;
        c.uv = glm::vec2(0.5f);
        m.vertices.push_back(c);
        for (int s = 0; s <= segments; ++s) {
            const float phi = 2.0f * kPi * float(s) / float(segments);
            Vertex v = c;
            v.position = glm::vec3(0.5f * std::cos(phi), float(k), -0.5f * std::sin(phi));
            v.uv = glm::vec2(0.5f + 0.5f * std::cos(phi), 0.5f + 0.5f * std::sin(phi));
            m.vertices.push_back(v);
        }
        for (uint32_t s = 0; s < uint32_t(segments); ++s) {
            const uint32_t a = center + 1 + s;
            if (k) m.indices.insert(m.indices.end(), {center, a, a + 1});
            else m.indices.insert(m.indices.end(), {center, a + 1, a});
        }
    }
    return m;
}

}  // namespace parallax
