#include "tests/render/render_testing.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image/image_io.hpp"
#include "render/multiview_probe.hpp"
#include "render/scene/procedural_mesh.hpp"

namespace parallax::testing {

void VulkanTest::SetUp() {
    const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
    cache_root_ = std::filesystem::temp_directory_path() /
                  ("parallax_cache_" + std::to_string(::getpid()) + "_" + test->test_suite_name() + "." + test->name());
    std::filesystem::remove_all(cache_root_);
    if (const char* previous = std::getenv("PARALLAX_CACHE_DIR")) previous_cache_root_ = previous;
    ::setenv("PARALLAX_CACHE_DIR", cache_root_.c_str(), 1);
    vk::ContextOptions options;
    options.validation = true;
    ctx_ = std::make_unique<vk::VulkanContext>(options);
}

void VulkanTest::TearDown() {
    const auto messages = ctx_->validation_messages();
    for (const auto& m : messages) ADD_FAILURE() << "validation: " << m;
    ctx_.reset();
    std::error_code ec;
    std::filesystem::remove_all(cache_root_, ec);
    if (previous_cache_root_) ::setenv("PARALLAX_CACHE_DIR", previous_cache_root_->c_str(), 1);
    else ::unsetenv("PARALLAX_CACHE_DIR");
}

bool multiview_renders_correctly(vk::VulkanContext& ctx) { return probe_multiview(ctx).multiview_correct; }

HmdProfile vive_at_two_fifths() {
    HmdProfile hmd = resolve_hmd("vive-90");
    hmd.eye_resolution = {432, 480};
    hmd.ipd_m = 0.0f;
    return hmd;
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

void add_box(Scene& scene, const glm::vec3& centre, const glm::vec3& size, const Material& material) {
    scene.materials.push_back(material);
    const glm::vec3 h = 0.5f * size;
    const int32_t base = static_cast<int32_t>(scene.vertices.size());
    const uint32_t first = static_cast<uint32_t>(scene.indices.size());
    for (int axis = 0; axis < 3; ++axis)
        for (float sign : {-1.0f, 1.0f}) {
            glm::vec3 n(0.0f);
            n[axis] = sign;
            const glm::vec3 u = glm::vec3(n.y + n.z != 0.0f ? 1.0f : 0.0f, n.x != 0.0f ? 1.0f : 0.0f, 0.0f);
            const glm::vec3 v = glm::cross(n, u);
            const uint32_t start = static_cast<uint32_t>(scene.vertices.size()) - base;
            for (int i = 0; i < 4; ++i) {
                Vertex vert;
                vert.position = (n + ((i & 1) ? 1.0f : -1.0f) * u + ((i & 2) ? 1.0f : -1.0f) * v) * h;
                vert.normal = n;
                vert.tangent = glm::vec4(u, 1.0f);
                vert.uv = glm::vec2((i & 1) ? 1.0f : 0.0f, (i & 2) ? 1.0f : 0.0f);
                scene.vertices.push_back(vert);
            }
            for (uint32_t i : {0u, 1u, 3u, 0u, 3u, 2u}) scene.indices.push_back(start + i);
        }
    Primitive p;
    p.first_index = first;
    p.index_count = 36;
    p.vertex_offset = base;
    p.material = static_cast<int>(scene.materials.size() - 1);
    p.bounds_min = -h;
    p.bounds_max = h;
    scene.primitives.push_back(p);
    Instance inst;
    inst.primitive = static_cast<int>(scene.primitives.size() - 1);
    inst.world[3] = glm::vec4(centre, 1.0f);
    scene.instances.push_back(inst);
}

void add_mesh(Scene& scene, const MeshData& mesh, const Material& material, const glm::mat4& world,
              const glm::vec3& bounds_min, const glm::vec3& bounds_max) {
    scene.materials.push_back(material);
    Primitive p;
    p.first_index = static_cast<uint32_t>(scene.indices.size());
    p.index_count = static_cast<uint32_t>(mesh.indices.size());
    p.vertex_offset = static_cast<int32_t>(scene.vertices.size());
    p.material = static_cast<int>(scene.materials.size() - 1);
    p.bounds_min = bounds_min;
    p.bounds_max = bounds_max;
    scene.vertices.insert(scene.vertices.end(), mesh.vertices.begin(), mesh.vertices.end());
    scene.indices.insert(scene.indices.end(), mesh.indices.begin(), mesh.indices.end());
    scene.primitives.push_back(p);
    Instance inst;
    inst.primitive = static_cast<int>(scene.primitives.size() - 1);
    inst.world = world;
    scene.instances.push_back(inst);
}

void add_sphere(Scene& scene, const glm::vec3& centre, float radius, const Material& material) {
    glm::mat4 world(2.0f * radius);  // the unit sphere has radius 0.5
    world[3] = glm::vec4(centre, 1.0f);
    add_mesh(scene, make_sphere(64, 32), material, world, glm::vec3(-0.5f), glm::vec3(0.5f));
}

Scene lit_boxes_scene() {
    Scene scene;
    scene.name = "lit boxes";
    Material red, metal, grey;
    red.base_color_factor = glm::vec4(0.8f, 0.1f, 0.1f, 1.0f);
    red.metallic_factor = 0.0f;
    red.roughness_factor = 0.5f;
    metal.base_color_factor = glm::vec4(0.9f, 0.8f, 0.5f, 1.0f);
    metal.metallic_factor = 1.0f;
    metal.roughness_factor = 0.3f;
    grey.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    grey.metallic_factor = 0.0f;
    grey.roughness_factor = 0.9f;
    add_box(scene, glm::vec3(-0.3f, 0.0f, -1.0f), glm::vec3(0.3f), red);
    add_box(scene, glm::vec3(0.4f, 0.2f, -2.5f), glm::vec3(0.8f), metal);
    add_box(scene, glm::vec3(0.0f, -1.0f, -5.0f), glm::vec3(8.0f, 0.1f, 8.0f), grey);
    add_emissive_square(scene, glm::vec3(-1.0f, 0.6f, -3.0f), 0.2f, glm::vec3(0.9f, 0.9f, 0.2f));
    Light sun;
    sun.direction = glm::normalize(glm::vec3(-0.3f, -1.0f, -0.4f));
    sun.intensity = 2.0f;
    scene.lights.push_back(sun);
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(0.2f, 0.25f, 0.3f);
    return scene;
}

int max_channel_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
    int worst = a.size() == b.size() ? 0 : 255;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::abs(int(a[i]) - int(b[i])));
    return worst;
}

float max_channel_difference(const std::vector<float>& a, const std::vector<float>& b) {
    float worst = a.size() == b.size() ? 0.0f : INFINITY;
    for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) worst = std::max(worst, std::abs(a[i] - b[i]));
    return worst;
}

void save_panels(const StereoImages& images, const std::string& name) {
    std::filesystem::create_directories("test-output");
    const char* eyes[2] = {"left", "right"};
    for (int eye = 0; eye < 2; ++eye)
        write_png_rgba8("test-output/" + name + "_" + eyes[eye] + ".png", images.panel_width, images.panel_height,
                        images.panel[eye].data());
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

std::optional<std::string> multiview_view1_skip_reason(vk::VulkanContext& ctx) {
    const MultiviewProbe probe = probe_multiview(ctx);
    if (probe.multiview_correct) return std::nullopt;
    return "skipped: this device (" + ctx.device_name() + ") renders multiview view 1 wrongly (probe max difference " +
           std::to_string(probe.max_difference) + "); --stereo auto uses two-pass here (docs/rendering.md)";
}

StereoImages render_once(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, const Pose& head,
                         RendererOptions options) {
    StereoRenderer renderer(ctx, hmd, scene, options);
    renderer.render(head);
    return renderer.read_back();
}

HmdProfile SphereView::hmd() {
    const EyeFov fov{-0.4f, 0.4f, 0.4f, -0.4f};
    return small_hmd(kSize, kSize, fov, fov, 0.0f);
}

RendererOptions SphereView::options() {
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    options.distortion = false;
    return options;
}

Pose SphereView::head() {
    Pose head;
    head.position = glm::dvec3(0.0, 0.0, 3.0);
    return head;
}

StereoImages render_sphere(vk::VulkanContext& ctx, const Scene& scene, const RendererOptions& options) {
    return render_once(ctx, SphereView::hmd(), scene, SphereView::head(), options);
}

double worst_inside_disc(const StereoImages& images, double expected) {
    const int c = SphereView::kSize / 2;
    double worst = 0.0;
    for (int y = c - 12; y < c + 12; ++y)
        for (int x = c - 12; x < c + 12; ++x) {
            if ((x + 0.5 - c) * (x + 0.5 - c) + (y + 0.5 - c) * (y + 0.5 - c) > 144.0) continue;
            const float* p = &images.hdr[0][4 * (size_t(y) * SphereView::kSize + x)];
            for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(p[ch] - expected) / expected);
        }
    return worst;
}

Scene furnace(const Material& material) {
    Scene scene;
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(1.0f);
    add_sphere(scene, glm::vec3(0.0f), 1.0f, material);
    return scene;
}

}  // namespace parallax::testing
