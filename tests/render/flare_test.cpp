// Lens flare (section 4.2 of the algorithms digest) through the real renderer: the flare is
// the difference of the HDR images after the chain's effects with and without it.
#include <cmath>

#include "render/passes/flare_pass.hpp"
#include "render/stereo_views.hpp"
#include "tests/render/glare_testing.hpp"

namespace parallax::testing {
namespace {

// Different fovs per eye, so each eye's image centre — and so its flare line — differs.
const EyeFov kLeftFov{-0.6f, 0.4f, 0.45f, -0.45f};
const EyeFov kRightFov{-0.4f, 0.6f, 0.45f, -0.45f};
const glm::vec3 kTowardLight = glm::normalize(glm::vec3(0.18f, 0.12f, -1.0f));

Scene sun_scene(bool flare) {
    Scene scene;
    scene.name = "flare";
    Light sun;
    sun.type = Light::Type::Directional;
    sun.direction = -kTowardLight;
    sun.intensity = 3.0f;
    scene.lights.push_back(sun);
    if (flare) scene.effects.flare = FlareEffect{};
    return scene;
}

struct Flare {
    std::array<std::vector<float>, 2> luminance;  // per eye, with − without
    uint32_t width = 0, height = 0;
    double total(uint32_t eye) const {
        double s = 0.0;
        for (float v : luminance[eye]) s += v;
        return s;
    }
};

Flare render_flare(vk::VulkanContext& ctx, const HmdProfile& hmd, Scene scene, StereoMode mode) {
    RendererOptions options;
    options.stereo = mode;
    options.distortion = false;
    options.hdr_output = true;
    std::array<StereoImages, 2> images;
    for (int with = 0; with < 2; ++with) {
        scene.effects.flare.reset();
        if (with) scene.effects.flare = FlareEffect{};
        StereoRenderer renderer(ctx, hmd, scene, options);
        renderer.render(Pose{});
        images[size_t(with)] = renderer.read_back();
    }
    Flare flare;
    flare.width = images[0].hdr_width;
    flare.height = images[0].hdr_height;
    for (uint32_t eye = 0; eye < 2; ++eye)
        for (size_t i = 0; i < images[1].hdr[eye].size(); i += 4) {
            const float* a = &images[1].hdr[eye][i];
            const float* b = &images[0].hdr[eye][i];
            flare.luminance[eye].push_back(0.176f * (a[0] - b[0]) + 0.812f * (a[1] - b[1]) + 0.010f * (a[2] - b[2]));
        }
    return flare;
}

// Pixel coordinates (centres at +0.5) of the light's projection in one eye.
glm::dvec2 light_pixel(const HmdProfile& hmd, uint32_t eye, uint32_t width, uint32_t height) {
    const EyeView view = eye_views(hmd, Pose{})[eye];
    const glm::vec4 clip = view.projection * view.view * glm::vec4(kTowardLight, 0.0f);
    const glm::dvec2 ndc(clip.x / clip.w, clip.y / clip.w);
    return {(ndc.x * 0.5 + 0.5) * width, (ndc.y * 0.5 + 0.5) * height};
}

// The flare's luminance-weighted centroid's distance from the line through `light` and the
// image centre, and the angle between the line and the flare's principal axis.
struct LineFit {
    double centroid_offset_px = 0.0;
    double axis_angle_deg = 0.0;
};

LineFit fit_to_line(const Flare& flare, uint32_t eye, glm::dvec2 light) {
    const glm::dvec2 centre(flare.width * 0.5, flare.height * 0.5);
    const glm::dvec2 dir = glm::normalize(light - centre);
    double w = 0.0;
    glm::dvec2 mean(0.0);
    for (uint32_t y = 0; y < flare.height; ++y)
        for (uint32_t x = 0; x < flare.width; ++x) {
            const double v = std::max(0.0f, flare.luminance[eye][size_t(y) * flare.width + x]);
            w += v;
            mean += v * glm::dvec2(x + 0.5, y + 0.5);
        }
    mean /= w;
    double sxx = 0.0, syy = 0.0, sxy = 0.0;
    for (uint32_t y = 0; y < flare.height; ++y)
        for (uint32_t x = 0; x < flare.width; ++x) {
            const double v = std::max(0.0f, flare.luminance[eye][size_t(y) * flare.width + x]);
            const glm::dvec2 d = glm::dvec2(x + 0.5, y + 0.5) - mean;
            sxx += v * d.x * d.x;
            syy += v * d.y * d.y;
            sxy += v * d.x * d.y;
        }
    const double axis = 0.5 * std::atan2(2.0 * sxy, sxx - syy);
    const glm::dvec2 rel = mean - centre;
    LineFit fit;
    fit.centroid_offset_px = std::abs(rel.x * dir.y - rel.y * dir.x);
    double angle = std::abs(axis - std::atan2(dir.y, dir.x)) * 180.0 / M_PI;
    angle = std::fmod(angle, 180.0);
    fit.axis_angle_deg = std::min(angle, 180.0 - angle);
    return fit;
}

class FlareTest : public VulkanTest {};
class FlareModeTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

TEST_P(FlareModeTest, SpritesLieOnTheLineFromTheLightThroughEachEyesImageCentre) {
    const StereoMode mode = GetParam();
    const HmdProfile hmd = small_hmd(160, 144, kLeftFov, kRightFov);
    {
        const Flare flare = render_flare(ctx(), hmd, sun_scene(true), mode);
        for (uint32_t eye : judged_eyes(ctx(), mode)) {
            ASSERT_GT(flare.total(eye), 1.0) << "no flare in eye " << eye;
            const glm::dvec2 light = light_pixel(hmd, eye, flare.width, flare.height);
            const LineFit own = fit_to_line(flare, eye, light);
            EXPECT_LT(own.centroid_offset_px, 1.0) << "eye " << eye << " " << to_string(mode);
            EXPECT_LT(own.axis_angle_deg, 3.0) << "eye " << eye << " " << to_string(mode);
            // The other eye's line (its light and its centre) does not fit: each eye has its own.
            const LineFit other = fit_to_line(flare, eye, light_pixel(hmd, 1 - eye, flare.width, flare.height));
            EXPECT_GT(other.axis_angle_deg, 3.0 * own.axis_angle_deg + 2.0) << "eye " << eye;
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(mode);
}

TEST_P(FlareModeTest, VanishesWhenTheLightIsOccluded) {
    const StereoMode mode = GetParam();
    const HmdProfile hmd = small_hmd(96, 96, kLeftFov, kRightFov);
    {
        Scene open = sun_scene(true);
        const Flare visible = render_flare(ctx(), hmd, open, mode);
        Scene blocked = sun_scene(true);
        Material wall;
        wall.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
        // A box on the way to the light, in front of both eyes.
        add_box(blocked, kTowardLight * 3.0f, glm::vec3(1.0f, 1.0f, 0.2f), wall);
        const Flare hidden = render_flare(ctx(), hmd, blocked, mode);
        for (uint32_t eye : judged_eyes(ctx(), mode)) {
            ASSERT_GT(visible.total(eye), 1.0);
            EXPECT_LT(std::abs(hidden.total(eye)), 1e-3 * visible.total(eye)) << "eye " << eye << " " << to_string(mode);
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(mode);
}

INSTANTIATE_TEST_SUITE_P(BothModes, FlareModeTest, ::testing::Values(StereoMode::Multiview, StereoMode::TwoPass),
                         mode_name);

TEST_F(FlareTest, TheBrightestDirectionalLightMakesTheFlare) {
    Scene scene = sun_scene(true);
    Light dim = scene.lights.front();
    dim.direction = glm::vec3(0.0f, -1.0f, 0.0f);
    dim.intensity = 1.0f;
    scene.lights.insert(scene.lights.begin(), dim);
    Light point;
    point.type = Light::Type::Point;
    point.intensity = 1000.0f;
    scene.lights.push_back(point);
    const std::optional<FlareLight> light = flare_light(scene);
    ASSERT_TRUE(light);
    EXPECT_NEAR(glm::dot(light->toward, kTowardLight), 1.0f, 1e-6f);
    EXPECT_FALSE(flare_light(Scene{}));
}

}  // namespace
}  // namespace parallax::testing
