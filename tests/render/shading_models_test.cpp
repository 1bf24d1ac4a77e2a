// The shading models and rates (docs/rendering.md, "Shading models") on the real device
// with validation on: white furnaces for the PBS, Lambert and Lambert + Phong models per
// pixel and per vertex, mirror and refraction lookups against a CPU ray trace of the same
// environment, an ior-1 object vanishing, Gouraud shading missing a highlight that per-pixel
// shading catches, and the governor's distance switching far instances to per vertex.
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "render/draw_list.hpp"
#include "render/scene_gpu.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

class ShadingModelsTest : public VulkanTest {};

Material white(ShadingModel model) {
    Material m;
    m.model = model;
    m.metallic_factor = 0.0f;
    return m;
}

TEST_F(ShadingModelsTest, PbsWhiteFurnaceIsOneAtEveryReflectivityAndSmoothness) {
    for (float reflectivity : {0.0f, 0.3f, 1.0f})
        for (float smoothness : {0.0f, 0.5f, 0.97f}) {
            Material m = white(ShadingModel::Pbs);
            m.reflectivity = glm::vec3(reflectivity);
            m.smoothness = smoothness;
            EXPECT_LT(worst_inside_disc(render_sphere(ctx(), furnace(m)), 1.0), 0.02)
                << "reflectivity " << reflectivity << ", smoothness " << smoothness;
        }
}

TEST_F(ShadingModelsTest, LambertAndPhongFurnaceIsTheirSum) {
    Material diffuse_only = white(ShadingModel::LambertPhong);
    diffuse_only.specular = glm::vec3(0.0f);
    EXPECT_LT(worst_inside_disc(render_sphere(ctx(), furnace(diffuse_only)), 1.0), 0.02) << "Lambert alone";
    // k_d + k_s = 1: the pre-convolved Phong maps return the environment's radiance at every
    // shininess (the chain's levels and the interpolation between them).
    for (float shininess : {1.0f, 6.0f, 40.0f, 300.0f, 1024.0f}) {
        Material m = white(ShadingModel::LambertPhong);
        m.base_color_factor = glm::vec4(0.6f, 0.6f, 0.6f, 1.0f);
        m.specular = glm::vec3(0.4f);
        m.shininess = shininess;
        EXPECT_LT(worst_inside_disc(render_sphere(ctx(), furnace(m)), 1.0), 0.02) << "shininess " << shininess;
    }
    // The control: k_d + k_s = 0.5 renders 0.5, so the disc checked is the sphere.
    Material half = white(ShadingModel::LambertPhong);
    half.base_color_factor = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);
    half.specular = glm::vec3(0.2f);
    EXPECT_LT(worst_inside_disc(render_sphere(ctx(), furnace(half)), 0.5), 0.02);
}

TEST_F(ShadingModelsTest, PerVertexFurnaceIsOneInEveryModel) {
    Material mr = white(ShadingModel::MetallicRoughness);
    mr.roughness_factor = 0.5f;
    Material pbs = white(ShadingModel::Pbs);
    pbs.reflectivity = glm::vec3(0.5f);
    Material lambert_phong = white(ShadingModel::LambertPhong);
    lambert_phong.base_color_factor = glm::vec4(0.7f, 0.7f, 0.7f, 1.0f);
    lambert_phong.specular = glm::vec3(0.3f);
    for (Material m : {mr, pbs, lambert_phong}) {
        m.rate = ShadingRate::PerVertex;
        EXPECT_LT(worst_inside_disc(render_sphere(ctx(), furnace(m)), 1.0), 0.02) << "model " << int(m.model);
    }
}

// Radiance (r, g, b) = (L, 1 − L, 0.5) with L = (1 + d.y)/2: every channel linear in the
// direction's height, different per channel, smooth enough for bilinear lookups.
glm::dvec3 gradient_radiance(const glm::dvec3& d) {
    const double l = 0.5 * (1.0 + d.y);
    return {l, 1.0 - l, 0.5};
}

Scene gradient_scene() {
    Scene scene;
    scene.environment.kind = Environment::Kind::Map;
    HdrImage& map = scene.environment.map;
    map.width = 256;
    map.height = 128;
    map.rgba.resize(size_t(map.width) * map.height * 4);
    for (uint32_t y = 0; y < map.height; ++y) {
        const double lat = (0.5 - (y + 0.5) / map.height) * M_PI;  // row centres (docs/formats.md)
        const glm::dvec3 c = gradient_radiance({0.0, std::sin(lat), std::cos(lat)});
        for (uint32_t x = 0; x < map.width; ++x) {
            float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
            p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b), p[3] = 1.0f;
        }
    }
    scene.environment.map_path = "gradient";
    return scene;
}

// The view ray through pixel (x, y) of SphereView's eye, from (0, 0, 3).
glm::dvec3 pixel_ray(int x, int y) {
    const double n = SphereView::kSize;
    return glm::normalize(glm::dvec3(-0.4 + 0.8 * (x + 0.5) / n, 0.4 - 0.8 * (y + 0.5) / n, -1.0));
}

double fresnel_dielectric(double cos_i, double eta) {
    const double g2 = eta * eta - 1.0 + cos_i * cos_i;
    if (g2 < 0.0) return 1.0;
    const double g = std::sqrt(g2);
    const double a = (g - cos_i) / (g + cos_i), b = (cos_i * (g + cos_i) - 1.0) / (cos_i * (g - cos_i) + 1.0);
    return 0.5 * a * a * (1.0 + b * b);
}

// What the shader is meant to compute, traced on the CPU against the exact unit sphere.
glm::dvec3 expected_lookup(const Material& m, const glm::dvec3& d) {
    const glm::dvec3 o(0.0, 0.0, 3.0);
    const double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
    const glm::dvec3 n = glm::normalize(o + (-b - std::sqrt(disc)) * d);
    const glm::dvec3 mirror = gradient_radiance(glm::reflect(d, n));
    if (m.model == ShadingModel::Mirror) return mirror;
    const double ior = m.ior;
    glm::dvec3 t = glm::refract(d, n, 1.0 / ior);
    if (m.two_interfaces) {
        const glm::dvec3 exit_normal = glm::normalize(o + (-b - std::sqrt(disc)) * d + 2.0 * glm::dot(t, -n) * t);
        t = glm::refract(t, -exit_normal, ior);
    }
    const double f = fresnel_dielectric(glm::dot(n, -d), ior);
    return f * mirror + (1.0 - f) * gradient_radiance(t);
}

// Mean and worst absolute error over the central disc, in units of the radiance (≤ 1).
std::pair<double, double> lookup_error(const StereoImages& images, const Material& m) {
    const int c = SphereView::kSize / 2;
    double sum = 0.0, worst = 0.0;
    int count = 0;
    for (int y = c - 12; y < c + 12; ++y)
        for (int x = c - 12; x < c + 12; ++x) {
            if ((x + 0.5 - c) * (x + 0.5 - c) + (y + 0.5 - c) * (y + 0.5 - c) > 144.0) continue;
            const glm::dvec3 e = expected_lookup(m, pixel_ray(x, y));
            const float* p = &images.hdr[0][4 * (size_t(y) * SphereView::kSize + x)];
            for (int ch = 0; ch < 3; ++ch) {
                const double err = std::abs(p[ch] - e[ch]);
                sum += err;
                worst = std::max(worst, err);
                ++count;
            }
        }
    return {sum / count, worst};
}

TEST_F(ShadingModelsTest, MirrorAndRefractionMatchACpuRayTrace) {
    Material mirror = white(ShadingModel::Mirror);
    Material glass = white(ShadingModel::Refraction);
    glass.ior = 1.5f;
    Material ball = glass;
    ball.two_interfaces = true;
    Material diamond = ball;
    diamond.ior = 2.4f;
    for (const Material& m : {mirror, glass, ball, diamond}) {
        Scene scene = gradient_scene();
        add_sphere(scene, glm::vec3(0.0f), 1.0f, m);
        const auto [mean, worst] = lookup_error(render_sphere(ctx(), scene), m);
        // The mesh's 64 × 32 facets bend the normals a little; the lookups themselves are exact.
        EXPECT_LT(mean, 0.01) << "model " << int(m.model) << " ior " << m.ior << " two " << m.two_interfaces;
        EXPECT_LT(worst, 0.04) << "model " << int(m.model) << " ior " << m.ior << " two " << m.two_interfaces;
    }
    // The two approximations really differ (a ball lens bends twice as far).
    Scene single_scene = gradient_scene(), ball_scene = gradient_scene();
    add_sphere(single_scene, glm::vec3(0.0f), 1.0f, glass);
    add_sphere(ball_scene, glm::vec3(0.0f), 1.0f, ball);
    EXPECT_GT(max_channel_difference(render_sphere(ctx(), single_scene).hdr[0], render_sphere(ctx(), ball_scene).hdr[0]),
              0.1f);
}

TEST_F(ShadingModelsTest, RefractionWithIorOneIsInvisible) {
    const StereoImages empty = render_sphere(ctx(), gradient_scene());
    for (bool two : {false, true}) {
        Material m = white(ShadingModel::Refraction);
        m.ior = 1.0f;
        m.two_interfaces = two;
        Scene scene = gradient_scene();
        add_sphere(scene, glm::vec3(0.0f), 1.0f, m);
        EXPECT_LT(max_channel_difference(render_sphere(ctx(), scene).hdr[0], empty.hdr[0]), 0.01f) << "two " << two;
    }
}

// A tight Phong highlight centred between the sphere's vertices, under one light, 128-px eyes.
StereoImages render_highlight(vk::VulkanContext& ctx, const Material& m) {
    Scene scene;
    add_sphere(scene, glm::vec3(0.0f), 1.0f, m);
    // The normal halfway between vertex rows and columns near +Z (make_sphere's layout:
    // 5.625° steps, a vertex exactly at +Z), and the light that mirrors the eye in it.
    const double half_step = M_PI / 64.0;
    const glm::dvec3 n(std::sin(M_PI / 2 - half_step) * std::cos(1.5 * M_PI + half_step), std::cos(M_PI / 2 - half_step),
                       -std::sin(M_PI / 2 - half_step) * std::sin(1.5 * M_PI + half_step));
    const glm::dvec3 to_eye = glm::normalize(glm::dvec3(0, 0, 3) - n);
    Light light;
    light.direction = -glm::vec3(glm::reflect(-to_eye, n));
    light.intensity = 0.01f;
    scene.lights.push_back(light);
    const EyeFov fov{-0.4f, 0.4f, 0.4f, -0.4f};
    return render_once(ctx, small_hmd(128, 128, fov, fov, 0.0f), scene, SphereView::head(), SphereView::options());
}

float brightest(const std::vector<float>& rgba) {
    float best = 0.0f;
    for (size_t i = 0; i < rgba.size(); i += 4) best = std::max(best, rgba[i]);
    return best;
}

TEST_F(ShadingModelsTest, PerVertexShadingMissesAHighlightPerPixelShadingCatches) {
    Material shiny = white(ShadingModel::LambertPhong);
    shiny.base_color_factor = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    shiny.specular = glm::vec3(1.0f);
    shiny.shininess = 200.0f;
    Material gouraud = shiny;
    gouraud.rate = ShadingRate::PerVertex;
    const float per_pixel = brightest(render_highlight(ctx(), shiny).hdr[0]);
    const float per_vertex = brightest(render_highlight(ctx(), gouraud).hdr[0]);
    // The lobe's peak is (s + 1)/2π · 0.01 ≈ 0.32; the nearest vertices see it 8° off-peak.
    EXPECT_GT(per_pixel, 0.25f);
    EXPECT_GT(per_pixel, 3.0f * per_vertex) << per_pixel << " vs " << per_vertex;
}

TEST_F(ShadingModelsTest, PerVertexDiffuseMatchesPerPixelDiffuse) {
    Material matte = white(ShadingModel::LambertPhong);
    matte.specular = glm::vec3(0.0f);
    Material gouraud = matte;
    gouraud.rate = ShadingRate::PerVertex;
    const std::vector<float> a = render_highlight(ctx(), matte).hdr[0];
    const std::vector<float> b = render_highlight(ctx(), gouraud).hdr[0];
    const float peak = brightest(a);
    ASSERT_GT(peak, 0.002f);  // 0.01 lux on albedo 1: 0.01/π at normal incidence
    double worst = 0.0;
    for (size_t i = 0; i < a.size(); i += 4)
        if (a[i] > 0.3f * peak) worst = std::max(worst, double(std::abs(a[i] - b[i]) / a[i]));
    EXPECT_LT(worst, 0.03);
}

// The forward shaders are specialised to the models a scene uses; the mask must name each
// one, two-interface refraction apart from one-interface, or its materials would shade
// with no model at all (black).
TEST(ShadingModelMask, NamesEveryModelTheMaterialsUse) {
    std::vector<Material> materials(1);
    EXPECT_EQ(shading_model_mask(materials), 1u << 0);
    Material pbs;
    pbs.model = ShadingModel::Pbs;
    Material glass;
    glass.model = ShadingModel::Refraction;
    glass.two_interfaces = true;
    materials.push_back(pbs);
    materials.push_back(glass);
    EXPECT_EQ(shading_model_mask(materials), (1u << 0) | (1u << 1) | (1u << 5));
    materials.back().two_interfaces = false;
    EXPECT_EQ(shading_model_mask(materials), (1u << 0) | (1u << 1) | (1u << 4));
    Material phong, mirror;
    phong.model = ShadingModel::LambertPhong;
    mirror.model = ShadingModel::Mirror;
    EXPECT_EQ(shading_model_mask({phong, mirror}), (1u << 2) | (1u << 3));
    EXPECT_EQ(shading_model_mask({}), 0u);
}

TEST_F(ShadingModelsTest, GovernorDistanceShadesFarInstancesPerVertex) {
    Scene scene;
    Material near_material = white(ShadingModel::MetallicRoughness);
    add_sphere(scene, glm::vec3(0.0f, 0.0f, -3.0f), 1.0f, near_material);
    add_sphere(scene, glm::vec3(0.0f, 0.0f, -30.0f), 1.0f, near_material);
    Material asks = near_material;
    asks.rate = ShadingRate::PerVertex;
    add_sphere(scene, glm::vec3(2.0f, 0.0f, -3.0f), 1.0f, asks);
    Frustum everything{};  // planes every point is inside: nothing is culled
    for (auto& plane : everything.planes) plane = glm::vec4(0.0f, 0.0f, 0.0f, 1.0f);
    // Opaque draws are sorted nearest first: look each instance up by its index.
    auto per_vertex = [](const DrawList& list, int instance) {
        for (const DrawItem& item : list.opaque)
            if (item.instance == instance) return item.per_vertex;
        ADD_FAILURE() << "instance " << instance << " not drawn";
        return false;
    };
    const DrawList all_pixel = build_draw_list(scene, everything, glm::vec3(0.0f));
    ASSERT_EQ(all_pixel.opaque.size(), 3u);
    EXPECT_FALSE(per_vertex(all_pixel, 0));
    EXPECT_FALSE(per_vertex(all_pixel, 1));
    EXPECT_TRUE(per_vertex(all_pixel, 2));
    const DrawList governed = build_draw_list(scene, everything, glm::vec3(0.0f), 10.0f);
    EXPECT_FALSE(per_vertex(governed, 0));  // its nearest point is 2 m away
    EXPECT_TRUE(per_vertex(governed, 1));   // 29 m
    EXPECT_TRUE(per_vertex(governed, 2));
    EXPECT_NEAR(distance_to_bounds(scene.instances[1].world, scene.primitives[1].bounds_min,
                                   scene.primitives[1].bounds_max, glm::vec3(0.0f)),
                29.0f, 1e-4f);
    // The governor's last level, 0 m: every instance, even one whose bounds hold the viewer.
    add_sphere(scene, glm::vec3(0.0f), 1.0f, near_material);
    const DrawList everything_per_vertex = build_draw_list(scene, everything, glm::vec3(0.0f), 0.0f);
    ASSERT_EQ(everything_per_vertex.opaque.size(), 4u);
    for (const DrawItem& item : everything_per_vertex.opaque) EXPECT_TRUE(item.per_vertex) << item.instance;

    // Rendered: a governed far sphere is exactly the sphere whose material asks for per vertex.
    Material glossy = white(ShadingModel::MetallicRoughness);
    glossy.roughness_factor = 0.3f;
    Material glossy_gouraud = glossy;
    glossy_gouraud.rate = ShadingRate::PerVertex;
    Scene by_material = gradient_scene(), by_distance = gradient_scene();
    add_sphere(by_material, glm::vec3(0.0f), 1.0f, glossy_gouraud);
    add_sphere(by_distance, glm::vec3(0.0f), 1.0f, glossy);
    Light sun;  // a highlight, which Gouraud shading visibly changes
    sun.direction = glm::normalize(glm::vec3(-0.3f, -0.2f, -1.0f));
    by_material.lights.push_back(sun);
    by_distance.lights.push_back(sun);
    RendererOptions governed_options = SphereView::options();
    governed_options.per_vertex_beyond = 1.0f;  // the sphere's nearest point is 2 m away
    const StereoImages a = render_sphere(ctx(), by_material);
    const StereoImages b = render_sphere(ctx(), by_distance, governed_options);
    const StereoImages c = render_sphere(ctx(), by_distance);
    EXPECT_EQ(max_channel_difference(a.hdr[0], b.hdr[0]), 0.0f);
    EXPECT_GT(max_channel_difference(a.hdr[0], c.hdr[0]), 0.05f);
}

}  // namespace
}  // namespace parallax::testing
