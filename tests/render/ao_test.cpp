// Ambient obscurance and its indirect light (section 4.6 of the algorithms digest) through
// the real renderer: the accessibility A the forward pass reads (RendererOptions::ao_output;
// the obscurance is 1 − A) and the HDR image, on hand-built height fields whose answer is
// known: an open plane, a deep slot, boxes on a floor.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.hpp"
#include "render/passes/ao_kernel.hpp"
#include "render/passes/ao_pass.hpp"
#include "tests/render/camera_effects_testing.hpp"
#include "tests/render/shadow_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 60;  // not a multiple of 8: the block sum's windows meet the edge

AoEffect ao(int samples, int block, ShaftsPattern pattern = ShaftsPattern::Interleaved, int divisor = 1,
            AoMethod method = AoMethod::Containment) {
    AoEffect a;
    a.samples = samples;
    a.block = block;
    a.pattern = pattern;
    a.divisor = divisor;
    a.method = method;
    return a;
}

void constant_environment(Scene& scene) {
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(1.0f);
}

// A plane across the whole view at 2 m, turned 50° about x: a flat height field with a
// depth gradient (the reconstructed normals are not the view axis).
Scene open_plane(std::optional<AoEffect> fx) {
    Scene scene;
    scene.name = "ao_plane";
    add_box(scene, {0.0f, 0.0f, 0.0f}, {40.0f, 40.0f, 0.02f}, matte_white());
    scene.instances.back().world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -2.0f)) *
                                   glm::rotate(glm::mat4(1.0f), glm::radians(50.0f), glm::vec3(1.0f, 0.0f, 0.0f));
    constant_environment(scene);
    scene.effects.ao = fx;
    return scene;
}

// Looking down −Z into a slot `width` wide and 2 m deep between two blocks whose tops are
// 0.5 m away; the slot's floor at 2.5 m fills the middle of the view. `well`: closed on
// all four sides (a square shaft `width` across).
Scene slot_scene(std::optional<AoEffect> fx, float width = 0.2f, bool well = false) {
    Scene scene;
    scene.name = "ao_slot";
    const Material white = matte_white();
    const float h = width / 2;
    add_box(scene, {-(h + 2.0f), 0.0f, -1.5f}, {4.0f, 6.0f, 2.0f}, white);
    add_box(scene, {h + 2.0f, 0.0f, -1.5f}, {4.0f, 6.0f, 2.0f}, white);
    if (well) {
        add_box(scene, {0.0f, h + 1.5f, -1.5f}, {width, 3.0f, 2.0f}, white);
        add_box(scene, {0.0f, -(h + 1.5f), -1.5f}, {width, 3.0f, 2.0f}, white);
    }
    add_box(scene, {0.0f, 0.0f, -3.0f}, {8.0f, 6.0f, 1.0f}, white);  // the floor, its top at 2.5 m
    constant_environment(scene);
    scene.effects.ao = fx;
    return scene;
}

// The digest's obscurance 1 − (1/π) ∫ μ(d) cos⁺θ dω at the middle of the floor of the
// square well (half-width h, walls `depth` high), integrated here on a 512² grid of the
// cosine-weighted hemisphere: d = h / (sin θ · max|cos φ|, |sin φ|), escaping above the walls.
double well_obscurance(double h, double depth, double radius, double alpha) {
    const int n = 512;
    double sum = 0.0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const double phi = 2.0 * 3.14159265358979 * (i + 0.5) / n;
            const double s2 = (j + 0.5) / n;  // sin²θ, uniform under cosine weighting
            const double st = std::sqrt(s2), ct = std::sqrt(1.0 - s2);
            const double across = st * std::max(std::abs(std::cos(phi)), std::abs(std::sin(phi)));
            double d = h / across;
            if (d * ct > depth) d = 1e30;  // over the walls: open
            sum += std::pow(std::min(d / radius, 1.0), alpha);
        }
    return 1.0 - sum / (double(n) * n);
}

// Boxes of several sizes standing on a floor seen obliquely: contact creases, silhouettes
// against the floor, and some sky above the horizon.
Scene boxes_scene(std::optional<AoEffect> fx) {
    Scene scene;
    scene.name = "ao_boxes";
    const Material white = matte_white();
    add_box(scene, {0.0f, -1.05f, -4.0f}, {12.0f, 0.1f, 12.0f}, white);
    add_box(scene, {-0.6f, -0.6f, -3.0f}, {0.8f, 0.8f, 0.8f}, white);
    add_box(scene, {0.5f, -0.8f, -2.5f}, {0.4f, 0.4f, 0.4f}, white);
    add_box(scene, {0.3f, -0.5f, -4.0f}, {1.2f, 1.0f, 0.6f}, white);
    constant_environment(scene);
    scene.effects.ao = fx;
    return scene;
}

struct AoFrame {
    StereoImages images;
    FrameStats stats;
};

AoFrame render_ao(vk::VulkanContext& ctx, const Scene& scene, StereoMode mode, uint32_t size = kSize) {
    RendererOptions options;
    options.stereo = mode;
    options.distortion = false;
    options.hdr_output = true;
    options.ao_output = scene.effects.ao.has_value();
    options.depth_output = true;
    StereoRenderer renderer(ctx, camera_test_hmd(size), scene, options);
    AoFrame frame;
    frame.stats = renderer.render(Pose{});
    frame.images = renderer.read_back();
    return frame;
}

double obscurance_at(const AoFrame& f, uint32_t eye, uint32_t col, uint32_t row) {
    return 1.0 - f.images.ao[eye][size_t(row) * f.images.hdr_width + col];
}

double max_obscurance(const AoFrame& f, uint32_t eye) {
    double worst = 0.0;
    for (float a : f.images.ao[eye]) worst = std::max(worst, 1.0 - double(a));
    return worst;
}

// RMSE of the obscurance (in [0, 1]) over both judged eyes.
double obscurance_rmse(const AoFrame& a, const AoFrame& b, const std::vector<uint32_t>& eyes) {
    double sum = 0.0;
    size_t n = 0;
    for (uint32_t eye : eyes)
        for (size_t i = 0; i < a.images.ao[eye].size(); ++i) {
            const double d = double(a.images.ao[eye][i]) - double(b.images.ao[eye][i]);
            sum += d * d;
            ++n;
        }
    return std::sqrt(sum / double(n));
}

bool all_in_unit_interval(const std::vector<float>& values) {
    return std::all_of(values.begin(), values.end(), [](float v) { return std::isfinite(v) && v >= 0.0f && v <= 1.0f; });
}

bool has_pass(const FrameStats& stats, const char* name) {
    return std::any_of(stats.passes.begin(), stats.passes.end(), [&](const PassTime& p) { return p.pass == name; });
}

class AoTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

TEST_P(AoTest, OpenPlaneIsUnoccluded) {
    for (const AoEffect& fx : {ao(64, 1), ao(16, 4), ao(64, 4, ShaftsPattern::Interleaved, 2),
                               ao(16, 1, ShaftsPattern::Interleaved, 1, AoMethod::Raymarch)}) {
        const AoFrame f = render_ao(ctx(), open_plane(fx), GetParam());
        ASSERT_TRUE(has_pass(f.stats, "ao_depth") && has_pass(f.stats, "ao"));
        for (uint32_t eye : judged_eyes(ctx(), GetParam()))
            EXPECT_LE(max_obscurance(f, eye), 0.01) << "N " << fx.samples << ", M " << fx.block << ", eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, DeepWellApproachesOne) {
    // A square well 0.1 m across and 2 m deep, R = 1 m (every sample point of the floor's
    // middle stays in the view: points out of the image count as open), seen at 100² px
    // (the floor 3.7 px across): the estimate at the floor's middle against the integral
    // computed here, 0.89 at α = 1, 0.99 at α = 4; a wide well (1.2 m, 0.11) is much more open.
    constexpr uint32_t kWellSize = 100;
    for (float alpha : {1.0f, 4.0f}) {
        AoEffect deep = ao(256, 1);
        deep.radius_m = 1.0f;
        deep.alpha = alpha;
        AoEffect marched = deep;
        marched.method = AoMethod::Raymarch;
        const double expected = well_obscurance(0.05, 2.0, 1.0, alpha);
        EXPECT_GE(expected, 0.85);
        const AoFrame contained = render_ao(ctx(), slot_scene(deep, 0.1f, true), GetParam(), kWellSize);
        const AoFrame reference = render_ao(ctx(), slot_scene(marched, 0.1f, true), GetParam(), kWellSize);
        const AoFrame wide = render_ao(ctx(), slot_scene(deep, 1.2f, true), GetParam(), kWellSize);
        for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
            const double o = obscurance_at(contained, eye, kWellSize / 2, kWellSize / 2);
            EXPECT_NEAR(o, expected, 0.05) << "containment, alpha " << alpha << ", eye " << eye;
            EXPECT_NEAR(obscurance_at(reference, eye, kWellSize / 2, kWellSize / 2), expected, 0.05)
                << "ray march, alpha " << alpha << ", eye " << eye;
            EXPECT_LT(obscurance_at(wide, eye, kWellSize / 2, kWellSize / 2), 0.5 * o)
                << "a wider well is more open, alpha " << alpha << ", eye " << eye;
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, ContainmentAgreesWithTheRayMarch) {
    // At most one crossing within R holds on these boxes but for their far sides' backs:
    // the containment estimate and the marched μ(d) agree up to the sampling and the
    // march's 8 + 5 steps. Measured (two-pass, 60² eyes): 0.013 at α = 1, 0.031 at α = 4
    // (a steeper μ weighs the march's step error more).
    const std::vector<uint32_t> eyes = judged_eyes(ctx(), GetParam());
    for (float alpha : {1.0f, 4.0f}) {
        AoEffect contained = ao(256, 1);
        contained.alpha = alpha;
        AoEffect marched = contained;
        marched.method = AoMethod::Raymarch;
        const AoFrame a = render_ao(ctx(), boxes_scene(contained), GetParam());
        const AoFrame b = render_ao(ctx(), boxes_scene(marched), GetParam());
        const double rmse = obscurance_rmse(a, b, eyes);
        EXPECT_LE(rmse, 0.04) << "alpha " << alpha;
        // Not trivially equal: the boxes do occlude.
        EXPECT_GE(max_obscurance(a, 0), 0.3) << "alpha " << alpha;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, DarkensTheAmbientTermOnly) {
    AoEffect deep = ao(64, 4);
    deep.radius_m = 2.0f;
    // Ambient only: the image with AO is the image without it times A, pixel by pixel.
    const AoFrame with = render_ao(ctx(), slot_scene(deep), GetParam());
    const AoFrame without = render_ao(ctx(), slot_scene(std::nullopt), GetParam());
    // A sun only, no environment: AO changes nothing.
    const auto sunlit = [](std::optional<AoEffect> fx) {
        Scene scene = slot_scene(fx);
        scene.environment = Environment{};
        Light sun;
        sun.type = Light::Type::Directional;
        sun.direction = glm::normalize(glm::vec3(0.2f, 0.3f, -1.0f));
        sun.intensity = 3.0f;
        scene.lights.push_back(sun);
        return scene;
    };
    const AoFrame direct_with = render_ao(ctx(), sunlit(deep), GetParam());
    const AoFrame direct_without = render_ao(ctx(), sunlit(std::nullopt), GetParam());
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        double worst = 0.0, darkest = 1.0;
        for (size_t p = 0; p < with.images.ao[eye].size(); ++p) {
            const double a = with.images.ao[eye][p];
            darkest = std::min(darkest, a);
            for (size_t c = 0; c < 3; ++c) {
                const double expected = without.images.hdr[eye][p * 4 + c] * a;
                worst = std::max(worst, std::abs(with.images.hdr[eye][p * 4 + c] - expected));
            }
        }
        EXPECT_LE(worst, 2e-3) << "eye " << eye;
        EXPECT_LE(darkest, 0.6) << "the slot is dark, eye " << eye;
        EXPECT_LE(max_channel_difference(direct_with.images.hdr[eye], direct_without.images.hdr[eye]), 1e-6f)
            << "eye " << eye;
        EXPECT_GE(*std::max_element(direct_with.images.hdr[eye].begin(), direct_with.images.hdr[eye].end()), 0.1f)
            << "the sun lights the scene, eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, CheapIndirectBrightensByTheBounces) {
    AoEffect none = ao(64, 4);
    none.radius_m = 2.0f;
    AoEffect cheap = none;
    cheap.indirect = AoIndirect::Cheap;
    // Lambertian without a specular term: the whole image is the diffuse ambient term.
    const auto lambertian = [](Scene scene) {
        for (Material& m : scene.materials) {
            m.model = ShadingModel::LambertPhong;
            m.specular = glm::vec3(0.0f);
        }
        return scene;
    };
    const AoFrame plain = render_ao(ctx(), lambertian(slot_scene(none)), GetParam());
    const AoFrame bounced = render_ao(ctx(), lambertian(slot_scene(cheap)), GetParam());
    // L = a·E·A / (1 − a(1 − A)) against a·E·A: the factor 1 / (1 − a(1 − A)), a = 0.8.
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        double worst = 0.0;
        for (size_t p = 0; p < plain.images.ao[eye].size(); ++p) {
            const double a = plain.images.ao[eye][p];
            const double gain = 1.0 / (1.0 - 0.8 * (1.0 - a));
            for (size_t c = 0; c < 3; ++c) {
                const double expected = plain.images.hdr[eye][p * 4 + c] * gain;
                worst = std::max(worst, std::abs(bounced.images.hdr[eye][p * 4 + c] - expected));
            }
        }
        EXPECT_LE(worst, 4e-3) << "eye " << eye;
        EXPECT_GE(max_channel_difference(plain.images.hdr[eye], bounced.images.hdr[eye]), 0.02f) << "eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// A white floor against a red wall, lit by the environment: with colour bleeding the floor
// by the wall turns red (the wall's previous-frame colour where the samples are occluded);
// with the cheap indirect it stays grey. The first frame has no history: all disoccluded,
// so it equals the cheap indirect.
TEST_P(AoTest, BleedingCarriesTheOccludersColour) {
    const auto scene = [](AoIndirect indirect) {
        Scene s;
        s.name = "ao_bleeding";
        Material red = matte_white();
        red.base_color_factor = glm::vec4(0.9f, 0.05f, 0.05f, 1.0f);
        add_box(s, {0.0f, -1.05f, -3.0f}, {8.0f, 0.1f, 8.0f}, matte_white());
        add_box(s, {0.6f, 0.0f, -3.0f}, {0.1f, 2.0f, 4.0f}, red);
        constant_environment(s);
        AoEffect fx = ao(64, 4);
        fx.radius_m = 1.0f;
        fx.indirect = indirect;
        s.effects.ao = fx;
        return s;
    };
    RendererOptions options;
    options.stereo = GetParam();
    options.distortion = false;
    options.hdr_output = true;
    options.ao_output = true;
    const Scene bleeding_scene = scene(AoIndirect::Bleeding), cheap_scene = scene(AoIndirect::Cheap);
    StereoRenderer bleeding(ctx(), camera_test_hmd(kSize), bleeding_scene, options);
    StereoRenderer cheap(ctx(), camera_test_hmd(kSize), cheap_scene, options);
    // Display times one refresh apart: without them every frame is a first frame (history cleared).
    const int64_t t0 = 1'000'000'000, refresh = 11'111'111;
    const FrameStats first = bleeding.render(Pose{}, t0);
    EXPECT_TRUE(has_pass(first, "ao_history") && has_pass(first, "ao_bleed_sum_y"));
    const StereoImages first_images = bleeding.read_back();
    cheap.render(Pose{});
    const StereoImages cheap_images = cheap.read_back();
    bleeding.render(Pose{}, t0 + refresh);
    const StereoImages second = bleeding.read_back();
    // The floor just left of the wall's foot (which is at column ~40, row ~48 at 3 m).
    const auto redness = [](const StereoImages& im, uint32_t eye) {
        double r = 0.0, g = 0.0;
        for (uint32_t row = kSize * 5 / 8; row < kSize * 7 / 8; ++row)
            for (uint32_t col = kSize / 2; col < kSize / 2 + 8; ++col) {
                const size_t p = (size_t(row) * im.hdr_width + col) * 4;
                if (im.ao[eye][p / 4] > 0.97f) continue;  // only where something occludes
                r += im.hdr[eye][p];
                g += im.hdr[eye][p + 1];
            }
        return g > 0.0 ? r / g : 0.0;
    };
    for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
        EXPECT_LE(max_channel_difference(first_images.hdr[eye], cheap_images.hdr[eye]), 2e-3f)
            << "no history yet: the cheap indirect, eye " << eye;
        EXPECT_GE(redness(second, eye), 1.07 * redness(cheap_images, eye)) << "the wall's red on the floor, eye " << eye;
        EXPECT_TRUE(all_finite_nonnegative(second.hdr[eye])) << "eye " << eye;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, InterleavedConvergesToTheFullEstimate) {
    const std::vector<uint32_t> eyes = judged_eyes(ctx(), GetParam());
    const AoFrame reference = render_ao(ctx(), boxes_scene(ao(1024, 1)), GetParam());
    std::vector<double> errors;
    for (int n : {16, 64, 256}) errors.push_back(obscurance_rmse(render_ao(ctx(), boxes_scene(ao(n, 4)), GetParam()), reference, eyes));
    for (size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << "N step " << i;
    // Measured (two-pass): 0.045, 0.031, 0.026 — what is left at N = 256 is the 4×4 block
    // sum's average across the boxes' contact creases, where the obscurance changes fast.
    EXPECT_LE(errors.back(), 0.7 * errors.front());
    EXPECT_LE(errors.back(), 0.05);
    // At one sample per pixel (N = 16, M = 4) the interleaved sets and the block sum beat
    // the same sample everywhere (banding) and a random one per pixel (noise).
    const double identical = obscurance_rmse(render_ao(ctx(), boxes_scene(ao(16, 4, ShaftsPattern::Identical)), GetParam()), reference, eyes);
    const double independent = obscurance_rmse(render_ao(ctx(), boxes_scene(ao(16, 4, ShaftsPattern::Independent)), GetParam()), reference, eyes);
    // Measured (two-pass): 0.045 against identical 0.074 and independent 0.137.
    EXPECT_LT(errors[0], 0.7 * identical) << "interleaved " << errors[0] << ", identical " << identical;
    EXPECT_LT(errors[0], 0.7 * independent) << "interleaved " << errors[0] << ", independent " << independent;
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

// Where a pixel lies against the silhouettes of a depth image: within 2 px of a neighbour
// at more than 1.5× or less than 1/1.5 of its view depth (a jump, not a slope: a wall seen
// at a grazing angle changes by less), on the nearer or the farther surface, or away.
enum class EdgeSide { Away, Nearer, Farther };

EdgeSide edge_side(const std::vector<float>& z, int w, int h, int x, int y) {
    const float here = z[size_t(y) * w + x];  // reverse-Z: larger is nearer
    bool farther_there = false, nearer_there = false;
    for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
            const float there = z[size_t(std::clamp(y + dy, 0, h - 1)) * w + std::clamp(x + dx, 0, w - 1)];
            if (std::abs(there - here) <= (1.0f / 3.0f) * std::max(there, here)) continue;
            (there < here ? farther_there : nearer_there) = true;
        }
    if (nearer_there) return EdgeSide::Farther;
    return farther_there ? EdgeSide::Nearer : EdgeSide::Away;
}

// The obscurance RMSE of `a` against `b` over the judged eyes' pixels on `side`.
double obscurance_rmse_on(const AoFrame& a, const AoFrame& b, const std::vector<uint32_t>& eyes, EdgeSide side) {
    const int w = int(b.images.hdr_width), h = int(b.images.hdr_height);
    double sum = 0.0;
    size_t n = 0;
    for (uint32_t eye : eyes)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                if (edge_side(b.images.depth[eye], w, h, x, y) != side) continue;
                const size_t i = size_t(y) * w + x;
                const double d = double(a.images.ao[eye][i]) - double(b.images.ao[eye][i]);
                sum += d * d;
                ++n;
            }
    return n ? std::sqrt(sum / double(n)) : std::nan("");
}

// A slot 0.6 m wide (its floor 2.5 m away, its walls 2 m high) half hidden by a plate 0.3 m
// from the eye whose edge runs down the middle of the view: the open plate (O ≈ 0) against
// the slot's occluded floor and walls, a silhouette with the obscurance on one side only.
Scene plate_over_slot(std::optional<AoEffect> fx) {
    Scene scene = slot_scene(fx, 0.6f);
    add_box(scene, {-0.5f, 0.0f, -0.3f}, {1.0f, 6.0f, 0.02f}, matte_white());
    return scene;
}

// At ½ and ¼ size the obscurance is the full-size estimate's (the same N and M) but for
// the fraction's resolution, and none crosses a silhouette: the plate's edge would take the
// slot's obscurance, and the slot's the plate's openness, if the upsample did not compare
// depths.
TEST_P(AoTest, FractionsKeepSilhouettesSharp) {
    const std::vector<uint32_t> eyes = judged_eyes(ctx(), GetParam());
    constexpr uint32_t kLarger = 120;  // ¼ size: 30 texels across
    const AoFrame full = render_ao(ctx(), plate_over_slot(ao(64, 4)), GetParam(), kLarger);
    ASSERT_GE(max_obscurance(full, 0), 0.3);
    for (int divisor : {2, 4}) {
        const AoFrame part =
            render_ao(ctx(), plate_over_slot(ao(64, 4, ShaftsPattern::Interleaved, divisor)), GetParam(), kLarger);
        const double nearer = obscurance_rmse_on(part, full, eyes, EdgeSide::Nearer);
        const double farther = obscurance_rmse_on(part, full, eyes, EdgeSide::Farther);
        const double away = obscurance_rmse_on(part, full, eyes, EdgeSide::Away);
        std::printf("1/%d size: obscurance RMSE %.4f on the nearer side of a silhouette, %.4f on the farther, %.4f away\n",
                    divisor, nearer, farther, away);
        // Measured (two-pass, 120² eyes): ½ 0.0000, 0.111, 0.025; ¼ 0.0000, 0.128, 0.053.
        // The upsample without its depth test (a plain bilinear one): ½ 0.0000, 0.179;
        // ¼ 0.038, 0.208. What the farther side keeps is the full estimate's own steep
        // halo there (the plate is a cliff in the depth buffer's height field), which the
        // fraction resolves more coarsely.
        EXPECT_LE(nearer, 0.01) << "1/" << divisor << ": the slot's obscurance leaked onto the plate";
        EXPECT_LE(farther, 0.15) << "1/" << divisor << ": the plate's openness leaked into the slot";
        EXPECT_LE(away, 0.07) << "1/" << divisor;
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

TEST_P(AoTest, ExtremesStayFinite) {
    struct Case {
        const char* what;
        AoEffect fx;
    };
    std::vector<Case> cases;
    AoEffect tiny = ao(16, 4);
    tiny.radius_m = 1e-4f;
    cases.push_back({"R = 0.1 mm", tiny});
    AoEffect soft = ao(16, 4);
    soft.alpha = 1e-3f;
    cases.push_back({"alpha = 0.001", soft});
    AoEffect hard = ao(16, 4);
    hard.alpha = 1e3f;
    cases.push_back({"alpha = 1000", hard});
    cases.push_back({"M = 1, N = 1", ao(1, 1)});
    cases.push_back({"N = 3 < M² = 64", ao(3, 8)});
    cases.push_back({"ray march, N < M²", ao(5, 4, ShaftsPattern::Interleaved, 1, AoMethod::Raymarch)});
    cases.push_back({"¼ scale", ao(16, 4, ShaftsPattern::Interleaved, 4)});
    for (const Case& c : cases) {
        // Boxes with sky above the horizon, then depth steps of 1 cm and of 10 km: a thin
        // slab 1 cm in front of a wall, and a near box against a wall 10 km away.
        Scene steps = boxes_scene(c.fx);
        add_box(steps, {0.0f, 0.0f, -2.0f}, {0.6f, 0.6f, 0.01f}, matte_white());
        add_box(steps, {0.0f, 0.0f, -2.015f}, {40.0f, 40.0f, 0.01f}, matte_white());
        Scene far = boxes_scene(c.fx);
        far.instances.erase(far.instances.begin());  // no floor: the 10 km wall behind the boxes
        add_box(far, {0.0f, 0.0f, -1e4f}, {3e4f, 3e4f, 10.0f}, matte_white());
        const Scene sky_part = boxes_scene(c.fx);
        for (const Scene* scene : std::initializer_list<const Scene*>{&steps, &far, &sky_part}) {
            const AoFrame f = render_ao(ctx(), *scene, GetParam());
            for (uint32_t eye : judged_eyes(ctx(), GetParam())) {
                EXPECT_TRUE(all_in_unit_interval(f.images.ao[eye])) << c.what << ", eye " << eye;
                EXPECT_TRUE(all_finite_nonnegative(f.images.hdr[eye])) << c.what << ", eye " << eye;
            }
            if (scene == &sky_part) {
                EXPECT_EQ(f.images.ao[0][0], 1.0f) << c.what << ": the sky (top left) is open";
            }
        }
        if (c.fx.radius_m < 1e-3f || c.fx.alpha < 0.01f) {
            // Nothing within R, or μ ≈ 1 at any distance: nothing is obscured.
            const AoFrame f = render_ao(ctx(), boxes_scene(c.fx), GetParam());
            EXPECT_LE(max_obscurance(f, 0), 0.02) << c.what;
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(GetParam());
}

INSTANTIATE_TEST_SUITE_P(Stereo, AoTest, ::testing::Values(StereoMode::TwoPass, StereoMode::Multiview), mode_name);

// The table the shader reads is the stratified set the digest's estimator needs: radial
// distances distributed by μ, directions cosine-distributed around the normal, each
// coordinate stratified (so N points fill their strata exactly once).
TEST(AoKernel, IsTheStratifiedCosineAndMuDistributedSet) {
    const auto sorted_strata = [](std::vector<double> v) {  // v sorted, as multiples of 1/size
        std::sort(v.begin(), v.end());
        for (double& x : v) x *= double(v.size());
        return v;
    };
    const float alpha = 2.0f;
    const uint32_t total = 27;  // 3³: the base-3 radical inverse of 0…26 is a permutation of i/27
    const std::vector<glm::vec4> points = ao_kernel(total, alpha);
    ASSERT_EQ(points.size(), kAoKernelCapacity);
    std::vector<double> r_alpha;
    for (uint32_t k = 0; k < total; ++k) {
        const glm::vec4 p = points[k];
        EXPECT_NEAR(glm::length(glm::vec3(p)), 1.0, 1e-6) << k;
        EXPECT_GE(p.z, 0.0f) << k << ": below the surface";
        EXPECT_GT(p.w, 0.0f) << k;
        EXPECT_LE(p.w, 1.0f) << k;
        r_alpha.push_back(std::pow(double(p.w), double(alpha)));
        if (k > 0) {  // u₂ = 0 at k = 0: no azimuth
            const double phi = std::atan2(double(p.y), double(p.x)), expected = 2.0 * M_PI * (k + 0.5) / total;
            EXPECT_NEAR(std::remainder(phi - expected, 2.0 * M_PI), 0.0, 1e-5) << k;
        }
    }
    const std::vector<double> r_strata = sorted_strata(r_alpha);
    for (uint32_t i = 1; i < total; ++i) EXPECT_NEAR(r_strata[i], double(i), 1e-4) << "(r/R)^α stratum " << i;
    // sin²θ is the base-2 radical inverse: 32 points fill the 32 strata once.
    std::vector<double> sin2_32;
    for (const glm::vec4& p : ao_kernel(32, 1.0f))
        if (p != glm::vec4(0.0f)) sin2_32.push_back(1.0 - double(p.z) * double(p.z));
    ASSERT_EQ(sin2_32.size(), 32u);
    const std::vector<double> s_strata = sorted_strata(sin2_32);
    for (uint32_t i = 0; i < 32; ++i) EXPECT_NEAR(s_strata[i], double(i), 1e-4) << "sin²θ stratum " << i;
    for (uint32_t k = total; k < kAoKernelCapacity; ++k) ASSERT_EQ(points[k], glm::vec4(0.0f)) << "padding " << k;
    EXPECT_THROW(ao_kernel(kAoKernelCapacity + 1, 1.0f), std::invalid_argument);
    EXPECT_THROW(ao_kernel(0, 1.0f), std::invalid_argument);
    // K = max(N/M², 1) per texel, M² texels a block.
    EXPECT_EQ(ao_kernel_total(64, 1), 64u);
    EXPECT_EQ(ao_kernel_total(64, 4), 64u);
    EXPECT_EQ(ao_kernel_total(10, 2), 8u);
    EXPECT_EQ(ao_kernel_total(2, 4), 16u);
    EXPECT_EQ(ao_kernel_total(1024, 8), kAoKernelCapacity);
}

class AoGraphTest : public VulkanTest {};

TEST_F(AoGraphTest, PassesOnlyWhenTheSceneAsks) {
    const auto passes = [&](const Scene& scene) {
        RendererOptions options;
        options.stereo = StereoMode::TwoPass;
        options.distortion = false;
        const StereoRenderer renderer(ctx(), camera_test_hmd(kSize), scene, options);
        return renderer.pass_names();
    };
    const auto runs = [](const std::vector<std::string>& names, const char* pass) {
        return std::find(names.begin(), names.end(), pass) != names.end();
    };
    const char* all[] = {"ao_depth", "ao", "ao_sum_x", "ao_sum_y", "ao_upsample", "ao_history", "ao_bleed_sum_x"};
    const std::vector<std::string> none = passes(boxes_scene(std::nullopt));
    for (const char* pass : all) EXPECT_FALSE(runs(none, pass)) << pass;
    const std::vector<std::string> interleaved = passes(boxes_scene(AoEffect{}));  // the default: M = 4, full size
    for (const char* pass : {"ao_depth", "ao", "ao_sum_x", "ao_sum_y"}) EXPECT_TRUE(runs(interleaved, pass)) << pass;
    EXPECT_FALSE(runs(interleaved, "ao_upsample") || runs(interleaved, "ao_history")) << "no bleeding asked";
    const std::vector<std::string> half = passes(boxes_scene(ao(16, 1, ShaftsPattern::Interleaved, 2)));
    EXPECT_TRUE(runs(half, "ao") && runs(half, "ao_upsample"));
    EXPECT_FALSE(runs(half, "ao_sum_x") || runs(half, "ao_sum_y")) << "M = 1: no block sum to do";
    // ao_depth and ao run before forward.
    const auto at = [&](const char* pass) { return std::find(interleaved.begin(), interleaved.end(), pass); };
    EXPECT_LT(at("ao_sum_y"), at("forward"));
}

TEST_F(AoGraphTest, BleedingRunsWithFoveationAndIsRefusedAtAFraction) {
    // With foveation the inset reads the periphery's obscurance and, with bleeding, its
    // bleeding image too (ao_inset; foveation_effects_test.cpp measures the pixels).
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.foveation = FoveationChoice::Fixed;
    const Scene plain = boxes_scene(AoEffect{});
    const StereoRenderer foveated(ctx(), camera_test_hmd(kSize), plain, options);
    const std::vector<std::string> names = foveated.pass_names();
    EXPECT_NE(std::find(names.begin(), names.end(), "ao_inset"), names.end());
    AoEffect full_size_bleeding;
    full_size_bleeding.indirect = AoIndirect::Bleeding;
    const Scene scene = boxes_scene(full_size_bleeding);
    const StereoRenderer bleeding_foveated(ctx(), camera_test_hmd(kSize), scene, options);
    const std::vector<std::string> bleeding_names = bleeding_foveated.pass_names();
    for (const char* pass : {"ao_inset", "ao_history", "forward_inset"})
        EXPECT_NE(std::find(bleeding_names.begin(), bleeding_names.end(), pass), bleeding_names.end()) << pass;
    AoEffect bleeding = ao(16, 4, ShaftsPattern::Interleaved, 2);
    bleeding.indirect = AoIndirect::Bleeding;
    const Scene half = boxes_scene(bleeding);
    options.foveation = FoveationChoice::Off;
    EXPECT_THROW(StereoRenderer(ctx(), camera_test_hmd(kSize), half, options), InputError);
}

}  // namespace
}  // namespace parallax::testing
