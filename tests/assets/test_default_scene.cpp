// The embedded default scene: modest, deterministic, spans 0.3 m to 50 m from the design
// head pose, exports to glTF that glTF-Validator accepts and that loads back the same.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "render/scene/scene_loader.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

const glm::vec3 kHead(0.0f, 1.6f, 0.0f);

uint32_t triangle_count(const Scene& s) {
    uint32_t n = 0;
    for (const Instance& i : s.instances) n += s.primitives[size_t(i.primitive)].index_count / 3;
    return n;
}

TEST(DefaultScene, ModestAndDeterministic) {
    const Scene a = make_default_scene(), b = make_default_scene();
    EXPECT_GT(triangle_count(a), 1000u);
    EXPECT_LE(triangle_count(a), 20000u);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_EQ(0, std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)));
    EXPECT_EQ(a.environment.kind, Environment::Kind::AnalyticSky);
    ASSERT_EQ(a.lights.size(), 1u);
    EXPECT_EQ(a.lights[0].type, Light::Type::Directional);
    bool metal = false, rough = false, emissive = false;
    for (const Material& m : a.materials) {
        metal |= m.metallic_factor == 1.0f;
        rough |= m.metallic_factor == 0.0f && m.roughness_factor >= 0.8f;
        emissive |= glm::length(m.emissive_factor) > 0.0f;
    }
    EXPECT_TRUE(metal && rough && emissive);
}

TEST(DefaultScene, SpansNearToFar) {
    const Scene s = make_default_scene();
    float nearest = 1e9f, farthest = 0.0f;
    for (const Instance& inst : s.instances) {
        const Primitive& p = s.primitives[size_t(inst.primitive)];
        if (p.bounds_max.y - p.bounds_min.y < 1e-6f) continue;  // the ground plane runs everywhere
        for (uint32_t i = 0; i < p.index_count; ++i) {
            const glm::vec3 w = glm::vec3(inst.world * glm::vec4(s.vertices[size_t(p.vertex_offset) + s.indices[p.first_index + i]].position, 1));
            const float d = glm::length(w - kHead);
            nearest = std::min(nearest, d);
            farthest = std::max(farthest, d);
        }
    }
    EXPECT_NEAR(nearest, 0.3f, 0.05f);
    EXPECT_GE(farthest, 50.0f);
    EXPECT_LE(farthest, 60.0f);
}

TEST(DefaultScene, FacesPointOutward) {
    const Scene s = make_default_scene();
    for (const Primitive& p : s.primitives) {
        const glm::vec3 center = 0.5f * (p.bounds_min + p.bounds_max);
        for (uint32_t t = 0; t < p.index_count; t += 3) {
            const glm::vec3 a = s.vertices[size_t(p.vertex_offset) + s.indices[p.first_index + t]].position;
            const glm::vec3 b = s.vertices[size_t(p.vertex_offset) + s.indices[p.first_index + t + 1]].position;
            const glm::vec3 c = s.vertices[size_t(p.vertex_offset) + s.indices[p.first_index + t + 2]].position;
            const glm::vec3 n = glm::cross(b - a, c - a);
            const glm::vec3 out = (a + b + c) / 3.0f - center;
            if (glm::length(out) < 1e-4f || glm::length(n) < 1e-9f) continue;
            const glm::vec3 stored = s.vertices[size_t(p.vertex_offset) + s.indices[p.first_index + t]].normal;
            ASSERT_GT(glm::dot(n, stored), 0.0f) << "winding disagrees with the normal in primitive " << p.first_index;
        }
    }
}

TEST(DefaultScene, ExportsAndLoadsBack) {
    const fs::path file = fs::temp_directory_path() / "parallax_default_scene_roundtrip.glb";
    const Scene s = make_default_scene();
    write_gltf(s, file);
    const Scene back = load_gltf(file);
    EXPECT_EQ(triangle_count(back), triangle_count(s));
    EXPECT_EQ(back.materials.size(), s.materials.size());
    ASSERT_EQ(back.lights.size(), 1u);
    EXPECT_NEAR(glm::dot(back.lights[0].direction, s.lights[0].direction), 1.0f, 1e-5f);
    fs::remove(file);
}

TEST(DefaultScene, PassesGltfValidator) {
    const fs::path tools = fs::path(PARALLAX_SOURCE_DIR) / "tools";
    if (!fs::exists(tools / "node_modules/gltf-validator")) {
        GTEST_SKIP() << "skipped: glTF-Validator not installed (run: cd tools && npm install)";
    }
    for (const char* name : {"parallax_default_scene.glb", "parallax_default_scene.gltf"}) {
        const fs::path file = fs::temp_directory_path() / name;
        write_gltf(make_default_scene(), file);
        const fs::path report = fs::temp_directory_path() / (std::string(name) + ".report.json");
        const std::string cmd = "node '" + (tools / "validate-gltf.js").string() + "' '" + file.string() + "' > '" + report.string() + "'";
        EXPECT_EQ(std::system(cmd.c_str()), 0) << "glTF-Validator reports errors; see " << report;
        fs::remove(file);
    }
}

}  // namespace
}  // namespace parallax
