// Light shafts (section 4.5 of the algorithms digest) through the real renderer: the HDR
// image the tone mapper reads (`--hdr`), against the single-scattering integral computed
// here, and the interleaved sampling's block sum against the full estimate.
#include <algorithm>
#include <cmath>
#include <vector>

#include "render/passes/shafts_pass.hpp"
#include "render/stereo_views.hpp"
#include "tests/render/camera_effects_testing.hpp"
#include "tests/render/shadow_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 44;  // not a multiple of 8: the block sum's windows meet the edge
constexpr float kWallZ = 4.0f;  // the wall's distance along −Z
constexpr float kWallRadiance = 0.5f;
constexpr float kSunLux = 10.0f;
constexpr double kPi = 3.14159265358979;

Medium medium(float sigma_t, float sigma_s, float far_m = 50.0f, float g = 0.0f) {
    Medium m;
    m.g = g;
    m.sigma_t = sigma_t;
    m.sigma_s = sigma_s;
    m.far_m = far_m;
    return m;
}

ShaftsEffect shafts(int samples, int block, ShaftsPattern pattern = ShaftsPattern::Interleaved, int divisor = 1) {
    ShaftsEffect s;
    s.samples = samples;
    s.block = block;
    s.pattern = pattern;
    s.divisor = divisor;
    return s;
}

Light sun(bool shadows) {
    Light light;
    light.type = Light::Type::Directional;
    light.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
    light.intensity = kSunLux;
    light.shadow.enabled = shadows;
    return light;
}

// Open sky on the left half of the view, an emissive wall at kWallZ on the right (its
// edge a silhouette down the middle), an unshadowed sun. A square behind the eyes keeps
// the scene's geometry non-empty when `wall` is false.
Scene wall_scene(std::optional<Medium> m, std::optional<ShaftsEffect> fx, bool wall = true) {
    Scene scene;
    scene.name = "shafts_wall";
    if (wall) add_emissive_square(scene, {5.0f, 0.0f, -kWallZ}, 10.0f, glm::vec3(kWallRadiance));
    else add_emissive_square(scene, {0.0f, 0.0f, 5.0f}, 0.1f, glm::vec3(0.0f));
    scene.lights.push_back(sun(false));
    scene.medium = m;
    scene.effects.shafts = fx;
    return scene;
}

// A closed room of matte slabs around the eyes (or without its ceiling), the sun shadowed,
// and a few slats in the ceiling's place when open so the sunlight falls in as shafts.
Scene room_scene(std::optional<Medium> m, std::optional<ShaftsEffect> fx, bool ceiling, bool slats = false) {
    Scene scene;
    scene.name = "shafts_room";
    const Material white = matte_white();
    add_box(scene, {0.0f, -1.6f, 0.0f}, {4.2f, 0.1f, 8.2f}, white);   // floor
    add_box(scene, {-2.0f, 0.0f, 0.0f}, {0.1f, 3.3f, 8.2f}, white);   // left
    add_box(scene, {2.0f, 0.0f, 0.0f}, {0.1f, 3.3f, 8.2f}, white);    // right
    add_box(scene, {0.0f, 0.0f, -4.0f}, {4.2f, 3.3f, 0.1f}, white);   // back
    add_box(scene, {0.0f, 0.0f, 4.0f}, {4.2f, 3.3f, 0.1f}, white);    // behind the eyes
    if (ceiling) add_box(scene, {0.0f, 1.6f, 0.0f}, {4.2f, 0.1f, 8.2f}, white);
    if (slats)
        for (int i = -3; i <= 3; ++i) add_box(scene, {0.0f, 1.6f, float(i)}, {4.2f, 0.1f, 0.5f}, white);
    scene.lights.push_back(sun(true));
    scene.medium = m;
    scene.effects.shafts = fx;
    return scene;
}

// Henyey–Greenstein: (1 − g²) / (4π (1 + g² − 2g cos θ)^{3/2}); 1/(4π) at g = 0.
double henyey_greenstein(double cos_theta, double g) {
    return (1.0 - g * g) / (4.0 * kPi * std::pow(1.0 + g * g - 2.0 * g * cos_theta, 1.5));
}

// The single-scattering integral in a constant, unshadowed medium along a ray of length s
// in direction d, plus the extinguished surface radiance:
// L e^{−σ_t s} + σ_s E p(θ) (1 − e^{−σ_t s}) / σ_t, θ between the sunlight and the way to the eye.
double closed_form(const Medium& m, double s, double surface, const glm::vec3& d) {
    const double p = henyey_greenstein(glm::dot(sun(false).direction, -d), m.g);
    const double along = m.sigma_t > 0.0f ? (1.0 - std::exp(-m.sigma_t * s)) / m.sigma_t : s;
    return surface * std::exp(-double(m.sigma_t) * s) + m.sigma_s * kSunLux * p * along;
}

// Worst relative error of the green channel against the closed form, over one eye's pixels.
double worst_against_closed_form(const HdrFrame& frame, const HmdProfile& hmd, uint32_t eye, const Medium& m) {
    const auto eyes = eye_views(hmd, Pose{});
    double worst = 0.0;
    for (uint32_t row = 0; row < kSize; ++row)
        for (uint32_t col = 0; col < kSize; ++col) {
            const glm::vec3 d = pixel_ray(eyes[eye], col, row, kSize);
            const glm::vec3 o = eyes[eye].position;
            const double t = (-kWallZ - o.z) / d.z;  // the wall's plane
            const bool on_wall = o.x + t * d.x >= 0.0;
            const double expected = on_wall ? closed_form(m, std::min(t, double(m.far_m)), kWallRadiance, d)
                                            : closed_form(m, m.far_m, 0.0, d);
            const double got = frame.images.hdr[eye][(size_t(row) * kSize + col) * 4 + 1];
            worst = std::max(worst, std::abs(got - expected) / expected);
        }
    return worst;
}

double max_difference(const HdrFrame& a, const HdrFrame& b, uint32_t eye) {
    return max_channel_difference(a.images.hdr[eye], b.images.hdr[eye]);
}

double rmse(const HdrFrame& a, const HdrFrame& b) {
    double sum = 0.0;
    size_t n = 0;
    for (uint32_t eye = 0; eye < 2; ++eye)
        for (size_t i = 0; i < a.images.hdr[eye].size(); ++i)
            if (i % 4 != 3) {
                const double d = a.images.hdr[eye][i] - b.images.hdr[eye][i];
                sum += d * d;
                ++n;
            }
    return std::sqrt(sum / double(n));
}

bool has_pass(const HdrFrame& frame, const char* name) {
    return std::any_of(frame.stats.passes.begin(), frame.stats.passes.end(),
                       [&](const PassTime& p) { return p.pass == name; });
}

class ShaftsTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

TEST_P(ShaftsTest, ConstantMediumEqualsTheClosedForm) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const Medium isotropic = medium(0.05f, 0.04f);
    struct Case {
        const char* what;
        ShaftsEffect fx;
        Medium m;
    };
    const Case cases[] = {
        {"full N = 64", shafts(64, 1), isotropic},
        {"interleaved M = 4", shafts(64, 4), isotropic},
        {"interleaved M = 8, N < M²", shafts(16, 8), isotropic},
        {"interleaved M = 4 at ½ scale", shafts(64, 4, ShaftsPattern::Interleaved, 2), isotropic},
        {"independent, ¼ scale", shafts(64, 4, ShaftsPattern::Independent, 4), isotropic},
        {"identical", shafts(64, 4, ShaftsPattern::Identical), isotropic},
        {"forward scattering g = 0.6", shafts(64, 1), medium(0.05f, 0.04f, 50.0f, 0.6f)},
        {"back scattering g = −0.5, M = 4", shafts(64, 4), medium(0.05f, 0.04f, 50.0f, -0.5f)},
    };
    for (const Case& c : cases) {
        const Medium& m = c.m;
        const HdrFrame frame = render_hdr_frame(ctx(), hmd, wall_scene(m, c.fx), GetParam());
        EXPECT_TRUE(has_pass(frame, "shafts") && has_pass(frame, "shafts_apply")) << c.what;
        for (uint32_t eye : judged_eyes(ctx(), GetParam()))
            EXPECT_LE(worst_against_closed_form(frame, hmd, eye, m), 0.02) << c.what << ", eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(ShaftsTest, FullyShadowedAddsNothing) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const auto render = [&](float sigma_s, bool ceiling) {
        return render_hdr_frame(ctx(), hmd, room_scene(medium(0.05f, sigma_s), shafts(64, 4), ceiling), GetParam());
    };
    const HdrFrame closed = render(0.04f, true), closed_clear = render(0.0f, true);
    const HdrFrame open = render(0.04f, false), open_clear = render(0.0f, false);
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        // Inside the closed room every sample is in the ceiling's shadow (the eyes too).
        EXPECT_LE(max_difference(closed, closed_clear, eye), 1e-4) << "eye " << eye;
        // Without the ceiling the same medium scatters sunlight into the view: the check
        // above would see it.
        EXPECT_GE(max_difference(open, open_clear, eye), 0.01) << "eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(ShaftsTest, ExtremeMediaStayFinite) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    // σ_t = 0 (and nothing scatters): exactly the image without a medium.
    const HdrFrame clear = render_hdr_frame(ctx(), hmd, wall_scene(std::nullopt, std::nullopt), GetParam());
    const HdrFrame vacuum = render_hdr_frame(ctx(), hmd, wall_scene(medium(0.0f, 0.0f), shafts(64, 4)), GetParam());
    // Very dense: every ray ends in the medium within millimetres; far at 10 km.
    const Medium dense = medium(1e3f, 1e3f, 1e4f);
    const HdrFrame fog = render_hdr_frame(ctx(), hmd, wall_scene(dense, shafts(64, 4)), GetParam());
    const double saturated = kSunLux / (4.0 * kPi);  // σ_s E p / σ_t, the surface gone
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        EXPECT_EQ(max_difference(vacuum, clear, eye), 0.0) << "eye " << eye;
        EXPECT_TRUE(all_finite_nonnegative(fog.images.hdr[eye])) << "eye " << eye;
        double worst = 0.0;
        for (size_t i = 1; i < fog.images.hdr[eye].size(); i += 4)
            worst = std::max(worst, std::abs(fog.images.hdr[eye][i] - saturated) / saturated);
        EXPECT_LE(worst, 0.02) << "eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(ShaftsTest, BlockSumIsExactForAConstantSignal) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const Medium m = medium(0.05f, 0.04f);
    // The sky alone: every ray is far_m long and lit, so every subset estimates one value.
    for (int n : {64, 8, 3}) {
        const HdrFrame full = render_hdr_frame(ctx(), hmd, wall_scene(m, shafts(n, 1), false), GetParam());
        for (int block : {2, 4, 8}) {
            const HdrFrame summed = render_hdr_frame(ctx(), hmd, wall_scene(m, shafts(n, block), false), GetParam());
            EXPECT_TRUE(has_pass(summed, "shafts_sum_x") && has_pass(summed, "shafts_sum_y"));
            for (uint32_t eye : judged_eyes(ctx(), GetParam()))
                EXPECT_LE(max_difference(summed, full, eye), 1e-3) << "N " << n << ", M " << block << ", eye " << eye;
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(ShaftsTest, InterleavedConvergesToTheFullEstimate) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const Medium m = medium(0.2f, 0.2f);
    const auto render = [&](const ShaftsEffect& fx) {
        return render_hdr_frame(ctx(), hmd, room_scene(m, fx, false, true), GetParam());
    };
    const HdrFrame reference = render(shafts(512, 1));
    const HdrFrame without = render_hdr_frame(ctx(), hmd, room_scene(m, shafts(512, 1), false, false), GetParam());
    // The slats' shadows are there to be resolved: they change the image.
    EXPECT_GE(rmse(reference, without), 0.01);
    std::vector<double> errors;
    for (int n : {16, 64, 256, 1024}) errors.push_back(rmse(render(shafts(n, 4)), reference));
    // Measured (two-pass, 44² eyes): 0.050, 0.043, 0.015, 0.0058 — what is left at N = 1024
    // is the reference's own sampling and the block sum's 4×4 average of the shafts' edges.
    for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << "N step " << i;
    EXPECT_LE(errors.back(), 0.2 * errors.front());
    // At the same N/M² samples per pixel the interleaved sets and the block sum beat the
    // same offsets everywhere (banding): the point of interleaving. At N = 16, M = 4 that is
    // one sample per pixel: 16 offsets over each block against one.
    const double identical = rmse(render(shafts(16, 4, ShaftsPattern::Identical)), reference);
    // Measured (two-pass): 0.050 against 0.228; with every texel at offset ½ (the
    // interleaving broken, the block sum kept) 0.204.
    EXPECT_LT(errors[0], 0.7 * identical) << "interleaved " << errors[0] << ", identical " << identical;
}

INSTANTIATE_TEST_SUITE_P(Stereo, ShaftsTest, ::testing::Values(StereoMode::TwoPass, StereoMode::Multiview), mode_name);

class ShaftsGraphTest : public VulkanTest {};

TEST_F(ShaftsGraphTest, PassesOnlyWithAMedium) {
    const HmdProfile hmd = camera_test_hmd(kSize);
    const auto passes = [&](const Scene& scene) {
        RendererOptions options;
        options.stereo = StereoMode::TwoPass;
        options.distortion = false;
        const StereoRenderer renderer(ctx(), hmd, scene, options);
        return renderer.pass_names();
    };
    const auto runs = [](const std::vector<std::string>& names, const char* pass) {
        return std::find(names.begin(), names.end(), pass) != names.end();
    };
    const std::vector<std::string> none = passes(wall_scene(std::nullopt, std::nullopt));
    for (const char* pass : {"shafts", "shafts_sum_x", "shafts_sum_y", "shafts_apply"}) EXPECT_FALSE(runs(none, pass)) << pass;
    const std::vector<std::string> interleaved = passes(wall_scene(Medium{}, std::nullopt));  // the default: M = 4
    for (const char* pass : {"shafts", "shafts_sum_x", "shafts_sum_y", "shafts_apply"}) EXPECT_TRUE(runs(interleaved, pass)) << pass;
    for (const ShaftsEffect& fx : {shafts(64, 1), shafts(64, 4, ShaftsPattern::Independent)}) {
        const std::vector<std::string> names = passes(wall_scene(Medium{}, fx));
        EXPECT_TRUE(runs(names, "shafts") && runs(names, "shafts_apply"));
        EXPECT_FALSE(runs(names, "shafts_sum_x") || runs(names, "shafts_sum_y")) << "no block sum to do";
    }
}

}  // namespace
}  // namespace parallax::testing
