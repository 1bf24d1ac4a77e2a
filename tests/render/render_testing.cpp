#include "tests/render/render_testing.hpp"

namespace parallax::testing {

void VulkanTest::SetUp() {
    vk::ContextOptions options;
    options.validation = true;
    ctx_ = std::make_unique<vk::VulkanContext>(options);
}

void VulkanTest::TearDown() {
    const auto messages = ctx_->validation_messages();
    for (const auto& m : messages) ADD_FAILURE() << "validation: " << m;
    ctx_.reset();
}

HmdProfile small_hmd(uint32_t width, uint32_t height, const EyeFov& left, const EyeFov& right, float ipd) {
    HmdProfile hmd;
    hmd.name = "test";
    hmd.refresh_hz = 90.0;
    hmd.eye_resolution = {width, height};
    hmd.ipd_m = ipd;
    hmd.fov = {left, right};
    return hmd;
}

void add_emissive_square(Scene& scene, const glm::vec3& c, float size, const glm::vec3& radiance) {
    Material m;
    m.name = "marker";
    m.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    m.metallic_factor = 0.0f;
    m.emissive_factor = radiance;
    m.double_sided = true;
    scene.materials.push_back(m);

    const float h = 0.5f * size;
    const int32_t base = static_cast<int32_t>(scene.vertices.size());
    for (int i = 0; i < 4; ++i) {
        Vertex v;
        v.position = glm::vec3((i & 1) ? h : -h, (i & 2) ? h : -h, 0.0f);
        v.normal = glm::vec3(0, 0, 1);
        scene.vertices.push_back(v);
    }
    Primitive p;
    p.first_index = static_cast<uint32_t>(scene.indices.size());
    p.index_count = 6;
    p.vertex_offset = base;
    p.material = static_cast<int>(scene.materials.size() - 1);
    p.bounds_min = glm::vec3(-h, -h, 0.0f);
    p.bounds_max = glm::vec3(h, h, 0.0f);
    for (uint32_t i : {0u, 1u, 3u, 0u, 3u, 2u}) scene.indices.push_back(i);
    scene.primitives.push_back(p);
    Instance inst;
    inst.primitive = static_cast<int>(scene.primitives.size() - 1);
    inst.world = glm::mat4(1.0f);
    inst.world[3] = glm::vec4(c, 1.0f);
    scene.instances.push_back(inst);
}

Centroid bright_centroid(const std::vector<float>& rgba, uint32_t width, uint32_t height, float threshold) {
    Centroid c;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const float* p = &rgba[4 * (size_t(y) * width + x)];
            const float lum = (p[0] + p[1] + p[2]) / 3.0f;
            if (!(lum > threshold)) continue;
            c.col += lum * (x + 0.5);
            c.row += lum * (y + 0.5);
            c.weight += lum;
        }
    if (c.weight > 0.0) {
        c.col /= c.weight;
        c.row /= c.weight;
    }
    return c;
}

StereoImages render_once(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, const Pose& head,
                         RendererOptions options) {
    StereoRenderer renderer(ctx, hmd, scene, options);
    renderer.render(head);
    return renderer.read_back();
}

}  // namespace parallax::testing
