// Punctual lights in real renders (validation on): a Lambert plane (no specular, no
// environment) under directional, point and spot lights. The CPU computes every plane
// pixel's radiance from KHR_lights_punctual's falloffs — inverse square with the range
// window for point and spot lights, the squared linear cone for spots — and the render
// must match it. Each light's type is a specialisation constant of the forward pass
// (shaders/shading.glsl, SCENE_LIGHT_TYPES): a light shaded as the wrong type fails here.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "tests/render/render_testing.hpp"
#include "tests/render/shadow_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 128;
const glm::vec3 kPlaneCentre{0.0f, -0.05f, -6.0f}, kPlaneSize{16.0f, 0.1f, 16.0f};  // top face y = 0
constexpr float kAlbedo = 0.8f;

HmdProfile hmd() {
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    return small_hmd(kSize, kSize, fov, fov);
}

Material lambert() {
    Material m;
    m.model = ShadingModel::LambertPhong;
    m.base_color_factor = glm::vec4(kAlbedo, kAlbedo, kAlbedo, 1.0f);
    m.specular = glm::vec3(0.0f);  // diffuse only: albedo · E / π
    return m;
}

Light directional(const glm::vec3& direction, float lux) {
    Light l;
    l.type = Light::Type::Directional;
    l.direction = glm::normalize(direction);
    l.intensity = lux;
    return l;
}

Light point(const glm::vec3& position, float candela, float range) {
    Light l;
    l.type = Light::Type::Point;
    l.position = position;
    l.intensity = candela;
    l.range = range;
    return l;
}

Light spot(const glm::vec3& position, const glm::vec3& direction, float candela, float inner, float outer) {
    Light l = point(position, candela, 0.0f);
    l.type = Light::Type::Spot;
    l.direction = glm::normalize(direction);
    l.inner_cone = inner;
    l.outer_cone = outer;
    return l;
}

// The plane as a grid of 25 cm cells, not one quad: lavapipe interpolates the slivers that
// near-plane clipping cuts from a 16 m triangle with errors of several per cent (found by
// this test), and the test is about the lights, not about clipping.
void add_grid_plane(Scene& scene) {
    glm::mat4 world(1.0f);
    world[0][0] = kPlaneSize.x;
    world[2][2] = kPlaneSize.z;
    world[3] = glm::vec4(kPlaneCentre.x, 0.0f, kPlaneCentre.z, 1.0f);
    add_mesh(scene, make_grid(64), lambert(), world, glm::vec3(-0.5f, 0.0f, -0.5f), glm::vec3(0.5f, 0.0f, 0.5f));
}

Scene plane_under(const std::vector<Light>& lights) {
    Scene scene;
    scene.name = "punctual lights on a plane";
    add_grid_plane(scene);
    scene.lights = lights;
    return scene;  // no environment: only the lights
}

// KHR_lights_punctual: the irradiance a light gives the plane point p (normal +y).
double irradiance(const Light& light, const glm::dvec3& p) {
    glm::dvec3 l;
    double attenuation = 1.0;
    if (light.type == Light::Type::Directional) {
        l = -glm::dvec3(light.direction);
    } else {
        const glm::dvec3 to_light = glm::dvec3(light.position) - p;
        const double d = glm::length(to_light);
        l = to_light / d;
        attenuation = 1.0 / (d * d);
        if (light.range > 0.0f) attenuation *= std::clamp(1.0 - std::pow(d / light.range, 4.0), 0.0, 1.0);
        if (light.type == Light::Type::Spot) {
            const double cos_outer = std::cos(light.outer_cone), cos_inner = std::cos(light.inner_cone);
            const double t = std::clamp((glm::dot(glm::dvec3(light.direction), -l) - cos_outer) /
                                            std::max(cos_inner - cos_outer, 1e-4), 0.0, 1.0);
            attenuation *= t * t;
        }
    }
    return light.intensity * attenuation * std::max(l.y, 0.0);
}

struct Agreement {
    int judged = 0, lit = 0, wrong = 0;
    double worst = 0.0;  // relative error
};

// Every plane pixel of `eye` against Σ albedo · E / π over the lights (green channel).
Agreement compare(const StereoImages& images, const std::vector<Light>& lights, int eye) {
    const auto eyes = eye_views(hmd(), looking_down());
    Agreement a;
    for (uint32_t row = 0; row < kSize; ++row)
        for (uint32_t col = 0; col < kSize; ++col) {
            const glm::vec3 dir = pixel_ray(eyes[eye], col, row, kSize);
            if (dir.y >= -0.05f) continue;
            const float t = -eyes[eye].position.y / dir.y;
            const glm::vec3 p = eyes[eye].position + t * dir;
            if (std::abs(p.x) > 7.5f || p.z < -13.5f || p.z > 1.5f) continue;  // off the plane's top
            double expected = 0.0;
            for (const Light& light : lights) expected += kAlbedo * irradiance(light, p) / M_PI;
            const double got = images.hdr[eye][4 * (row * kSize + col) + 1];
            const double error = std::abs(got - expected);
            ++a.judged;
            a.lit += expected > 1e-3;
            a.worst = std::max(a.worst, error / std::max(expected, 1e-2));
            a.wrong += error > 0.01 * expected + 2e-3;
        }
    return a;
}

class PunctualLightTest : public VulkanTest {
protected:
    void expect_matches(const std::vector<Light>& lights, int min_lit) {
        for (const StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
            RendererOptions options;
            options.stereo = mode;
            options.distortion = false;
            options.hdr_output = true;
            const StereoImages images = render_once(ctx(), hmd(), plane_under(lights), looking_down(), options);
            ASSERT_EQ(images.hdr_width, kSize);
            // Multiview's right eye only where the driver renders view 1 correctly
            // (multiview_view1_skip_reason); its left eye always.
            const auto view1_skip = mode == StereoMode::Multiview ? multiview_view1_skip_reason(ctx()) : std::nullopt;
            if (view1_skip) std::printf("multiview right eye not judged: %s\n", view1_skip->c_str());
            const int eyes = view1_skip ? 1 : 2;
            for (int e = 0; e < eyes; ++e) {
                SCOPED_TRACE(std::string(mode == StereoMode::TwoPass ? "two-pass" : "multiview") +
                             (e == 0 ? " left" : " right"));
                const Agreement a = compare(images, lights, e);
                EXPECT_GE(a.judged, int(kSize * kSize / 3));
                EXPECT_GE(a.lit, min_lit);
                EXPECT_EQ(a.wrong, 0) << "pixels off the formula by more than 1 %; worst " << a.worst;
            }
        }
    }
};

TEST_F(PunctualLightTest, DirectionalLightGivesIntensityTimesCosine) {
    expect_matches({directional({0.3f, -1.0f, 0.2f}, 2.0f)}, kSize * kSize / 3);
}

TEST_F(PunctualLightTest, PointLightFallsOffWithTheInverseSquareAndItsRangeWindow) {
    expect_matches({point({0.5f, 1.2f, -3.0f}, 6.0f, 0.0f)}, kSize * kSize / 3);
    expect_matches({point({-0.5f, 1.0f, -2.5f}, 6.0f, 3.0f)}, 1000);  // beyond 3 m: dark
}

TEST_F(PunctualLightTest, SpotLightFadesAcrossItsConeAndIsDarkOutside) {
    expect_matches({spot({0.0f, 2.5f, -3.5f}, {0.2f, -1.0f, -0.1f}, 40.0f, 0.25f, 0.45f)}, 300);
}

// One of each in one frame: the shader's light loop gives each light its own type.
TEST_F(PunctualLightTest, MixedTypesEachKeepTheirOwnFalloff) {
    expect_matches({spot({1.0f, 2.5f, -4.0f}, {0.0f, -1.0f, 0.2f}, 40.0f, 0.2f, 0.4f),
                    directional({-0.4f, -1.0f, 0.1f}, 0.3f), point({-1.5f, 1.0f, -2.0f}, 4.0f, 5.0f)},
                   kSize * kSize / 3);
}

}  // namespace
}  // namespace parallax::testing
