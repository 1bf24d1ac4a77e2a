// The embedded scene: needs no file, and is laid out to show stereo depth from 0.3 m to
// 50 m for a head at eye height 1.6 m above the origin looking down -Z (docs/scene.md).
// Deterministic: no randomness, so its renders can be golden images.
#include <glm/gtc/matrix_transform.hpp>

#include "render/scene/procedural_mesh.hpp"
#include "render/scene/scene_loader.hpp"

namespace parallax {
namespace {

Material pbr(const char* name, glm::vec3 color, float metallic, float roughness, glm::vec3 emissive = glm::vec3(0)) {
    Material m;
    m.name = name;
    m.base_color_factor = glm::vec4(color, 1.0f);
    m.metallic_factor = metallic;
    m.roughness_factor = roughness;
    m.emissive_factor = emissive;
    return m;
}

class DefaultSceneBuilder {
public:
    Scene build() {
        scene_.name = "default";
        const int ground = material(pbr("ground", {0.35f, 0.36f, 0.34f}, 0.0f, 0.9f));
        const int stone = material(pbr("rough stone", {0.62f, 0.58f, 0.52f}, 0.0f, 0.8f));
        const int gold = material(pbr("gold", {1.0f, 0.78f, 0.34f}, 1.0f, 0.25f));
        const int steel = material(pbr("brushed steel", {0.56f, 0.57f, 0.58f}, 1.0f, 0.45f));
        const int red = material(pbr("red plastic", {0.70f, 0.06f, 0.05f}, 0.0f, 0.4f));
        const int blue = material(pbr("blue paint", {0.08f, 0.20f, 0.62f}, 0.0f, 0.6f));
        const int marker = material(pbr("emissive marker", {1.0f, 1.0f, 1.0f}, 0.0f, 1.0f, {1.0f, 0.55f, 0.1f}));
        const int beacon = material(pbr("emissive beacon", {1.0f, 1.0f, 1.0f}, 0.0f, 1.0f, {0.2f, 0.8f, 1.0f}));

        const MeshData grid = make_grid(16), box = make_box(), sphere = make_sphere(32, 16), column = make_cylinder(24);
        const int ground_mesh = primitive(grid, ground);
        place(ground_mesh, {0, 0, -20}, {120, 1, 120});

        // Near field: a marker 0.3 m in front of the eyes, a table at arm's length.
        place(primitive(sphere, marker), {0.0f, 1.5f, -0.33f}, glm::vec3(0.04f));
        const int table = primitive(box, stone);
        place(table, {0.0f, 0.375f, -1.0f}, {0.8f, 0.75f, 0.6f});
        place(primitive(sphere, gold), {-0.15f, 0.9f, -1.0f}, glm::vec3(0.3f));
        place(primitive(box, red), {0.22f, 0.85f, -0.95f}, glm::vec3(0.2f));

        // Mid field: spheres and boxes from 2 m to 8 m, alternating sides.
        const int steel_sphere = primitive(sphere, steel), blue_box = primitive(box, blue), red_sphere = primitive(sphere, red);
        place(steel_sphere, {-1.2f, 0.5f, -2.0f}, glm::vec3(1.0f));
        place(blue_box, {1.5f, 0.6f, -3.0f}, glm::vec3(1.2f), 0.6f);
        place(red_sphere, {-2.0f, 0.75f, -5.0f}, glm::vec3(1.5f));
        place(blue_box, {2.5f, 1.0f, -8.0f}, glm::vec3(2.0f), 0.3f);

        // Far field: two rows of columns receding to 50 m, a wall closing the view at 50 m.
        const int stone_column = primitive(column, stone);
        for (int i = 0; i < 8; ++i) {
            const float z = -5.0f - 6.4f * float(i);
            place(stone_column, {-4.0f, 0.0f, z}, {0.6f, 4.0f, 0.6f});
            place(stone_column, {4.0f, 0.0f, z}, {0.6f, 4.0f, 0.6f});
        }
        place(table, {0.0f, 4.0f, -50.5f}, {16.0f, 8.0f, 1.0f});
        place(primitive(sphere, beacon), {6.0f, 3.0f, -30.0f}, glm::vec3(0.8f));
        place(primitive(sphere, gold), {0.0f, 2.0f, -20.0f}, glm::vec3(4.0f));

        scene_.environment.kind = Environment::Kind::AnalyticSky;
        scene_.environment.sun_direction = glm::normalize(glm::vec3(0.4f, 0.6f, 0.35f));
        Light sun;
        sun.type = Light::Type::Directional;
        sun.direction = -scene_.environment.sun_direction;
        sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
        sun.intensity = 3.0f;
        scene_.lights.push_back(sun);
        scene_.background = glm::vec3(0.5f, 0.6f, 0.75f);
        return std::move(scene_);
    }

private:
    int material(const Material& m) {
        scene_.materials.push_back(m);
        return int(scene_.materials.size() - 1);
    }

    int primitive(const MeshData& mesh, int material) {
        Primitive p;
        p.first_index = uint32_t(scene_.indices.size());
        p.index_count = uint32_t(mesh.indices.size());
        p.vertex_offset = int32_t(scene_.vertices.size());
        p.material = material;
        p.bounds_min = p.bounds_max = mesh.vertices.front().position;
        for (const Vertex& v : mesh.vertices) {
            p.bounds_min = glm::min(p.bounds_min, v.position);
            p.bounds_max = glm::max(p.bounds_max, v.position);
        }
        scene_.vertices.insert(scene_.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
        scene_.indices.insert(scene_.indices.end(), mesh.indices.begin(), mesh.indices.end());
        scene_.primitives.push_back(p);
        return int(scene_.primitives.size() - 1);
    }

    void place(int primitive, glm::vec3 position, glm::vec3 scale, float yaw = 0.0f) {
        glm::mat4 m = glm::translate(glm::mat4(1), position);
        m = glm::rotate(m, yaw, glm::vec3(0, 1, 0));
        scene_.instances.push_back({primitive, glm::scale(m, scale)});
    }

    Scene scene_;
};

}  // namespace

Scene make_default_scene() { return DefaultSceneBuilder().build(); }

}  // namespace parallax
