// Bloom (section 4.2 of the algorithms digest) through the real renderer: the HDR image
// after the chain's HDR effects (`--hdr`) with and without bloom, so the difference is the
// bloom alone, against what the digest's formulas say it must be (computed here).
#include <algorithm>
#include <cmath>
#include <limits>

#include <glm/gtc/packing.hpp>

#include "render/frame_resources.hpp"
#include "render/graph/gpu_timer.hpp"
#include "render/passes/bloom_pass.hpp"
#include "render/passes/composite_pass.hpp"
#include "render/stereo_views.hpp"
#include "tests/render/glare_testing.hpp"
#include "tests/render/hdr_source_pass.hpp"

namespace parallax::testing {
namespace {

constexpr EyeFov kSquareFov{-0.5f, 0.5f, 0.5f, -0.5f};  // angles: ±0.5 rad per axis
const double kSquareTanSpan = 2.0 * std::tan(0.5);      // the image's tangent span per axis

// A grey background (so the meter reads a sensible Y') and one emissive square.
Scene glowing_square_scene(const glm::vec3& centre, float size, const glm::vec3& radiance) {
    Scene scene;
    scene.name = "glowing_square";
    scene.background = glm::vec3(0.2f);
    add_emissive_square(scene, centre, size, radiance);
    return scene;
}

double luminance(const float* rgb) { return 0.176 * rgb[0] + 0.812 * rgb[1] + 0.010 * rgb[2]; }

// Per channel, summed over one eye: with − without the effect.
std::array<double, 3> added_energy(const HdrFrame& with, const HdrFrame& without, uint32_t eye) {
    std::array<double, 3> sum{};
    const auto& a = with.images.hdr[eye];
    const auto& b = without.images.hdr[eye];
    for (size_t i = 0; i < a.size(); i += 4)
        for (size_t c = 0; c < 3; ++c) sum[c] += double(a[i + c]) - double(b[i + c]);
    return sum;
}

// The part above the threshold, per channel, summed over one eye (shaders/bloom_bright.frag):
// rgb · max(Y_r − T, 0) / Y_r with Y_r = α · Y_xyz / Y', or Y itself without tone mapping.
std::array<double, 3> energy_above_threshold(const HdrFrame& frame, uint32_t eye, const BloomEffect& bloom,
                                             const std::optional<TonemapEffect>& tonemap) {
    const double scale = tonemap ? tonemap->key / 0.176 / frame.stats.exposure->adapted_luminance : 1.0;
    std::array<double, 3> sum{};
    const auto& hdr = frame.images.hdr[eye];
    for (size_t i = 0; i < hdr.size(); i += 4) {
        const double relative = scale * luminance(&hdr[i]);
        if (relative <= bloom.threshold) continue;
        for (size_t c = 0; c < 3; ++c) sum[c] += hdr[i + c] * (relative - bloom.threshold) / relative;
    }
    return sum;
}

class BloomTest : public VulkanTest {};
class BloomModeTest : public VulkanTest, public ::testing::WithParamInterface<StereoMode> {};

// The glare's sum over the image is strength × the sum above the threshold: the Gaussian
// spreads light, it neither makes nor loses any (light away from the edges).
TEST_P(BloomModeTest, AddsStrengthTimesTheEnergyAboveTheThreshold) {
    const StereoMode mode = GetParam();
    const HmdProfile hmd = small_hmd(128, 128, kSquareFov, kSquareFov, 0.0f);
    for (bool tone_map : {true, false}) {
        Scene scene = glowing_square_scene({0.0f, 0.0f, -2.0f}, 0.12f, {9.0f, 6.0f, 3.0f});
        if (tone_map) scene.effects.tonemap = TonemapEffect{};
        const HdrFrame without = render_hdr_frame(ctx(), hmd, scene, mode);
        BloomEffect bloom;
        bloom.sigma_deg = 2.0f;
        bloom.strength = 0.7f;
        scene.effects.bloom = bloom;
        const HdrFrame with = render_hdr_frame(ctx(), hmd, scene, mode);
        for (uint32_t eye : judged_eyes(ctx(), mode)) {
            const auto expected = energy_above_threshold(without, eye, bloom, scene.effects.tonemap);
            const auto added = added_energy(with, without, eye);
            for (size_t c = 0; c < 3; ++c) {
                ASSERT_GT(expected[c], 1.0) << "the square must be above the threshold";
                EXPECT_NEAR(added[c] / (bloom.strength * expected[c]), 1.0, 0.01)
                    << "channel " << c << " eye " << eye << " tonemap " << tone_map;
            }
        }
    }
    PX_SKIP_IF_EYE1_NOT_JUDGED(mode);
}

TEST_P(BloomModeTest, ALightSeenOnlyByTheRightEyeBloomsOnlyTheRightEye) {
    const StereoMode mode = GetParam();
    // The left eye sees up to 0.3 rad to its right, the right eye up to 0.5: a square at
    // ≈ 0.38 rad is in the right eye's image only.
    const HmdProfile hmd = small_hmd(96, 96, {-0.5f, 0.3f, 0.4f, -0.4f}, {-0.3f, 0.5f, 0.4f, -0.4f});
    Scene scene = glowing_square_scene({0.8f, 0.0f, -2.0f}, 0.08f, {20.0f, 20.0f, 20.0f});
    scene.effects.tonemap = TonemapEffect{};
    const HdrFrame without = render_hdr_frame(ctx(), hmd, scene, mode);
    scene.effects.bloom = BloomEffect{};
    scene.effects.bloom->sigma_deg = 3.0f;
    const HdrFrame with = render_hdr_frame(ctx(), hmd, scene, mode);
    EXPECT_LE(max_channel_difference(with.images.hdr[0], without.images.hdr[0]), 1e-3f);
    // One exposure for both eyes, and it counts the right eye's light.
    EXPECT_EQ(with.stats.exposure->adapted_luminance, without.stats.exposure->adapted_luminance);
    PX_SKIP_IF_EYE1_NOT_JUDGED(mode);
    EXPECT_GT(added_energy(with, without, 1)[1], 1.0);
}

INSTANTIATE_TEST_SUITE_P(BothModes, BloomModeTest, ::testing::Values(StereoMode::Multiview, StereoMode::TwoPass),
                         mode_name);

// Variance along x of the added light, in squared tangent units.
double added_variance_x(const HdrFrame& with, const HdrFrame& without, uint32_t eye) {
    const uint32_t w = with.images.hdr_width, h = with.images.hdr_height;
    double sum = 0.0, mean = 0.0, second = 0.0;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x < w; ++x) {
            const size_t i = 4 * (size_t(y) * w + x);
            const double d = luminance(&with.images.hdr[eye][i]) - luminance(&without.images.hdr[eye][i]);
            const double t = ((x + 0.5) / w - 0.5) * kSquareTanSpan;
            sum += d;
            mean += d * t;
            second += d * t * t;
        }
    mean /= sum;
    return second / sum - mean * mean;
}

// σ is in degrees of visual angle: the same σ° blurs the same angle at render scales 1 and
// 0.5. The glare's own width at σ → 0 (the ¼-size average and the bilinear upsampling, a
// fixed size in texels and so twice the angle at half scale) is measured at each scale
// and taken out of the variance; what remains is the Gaussian's σ².
TEST_F(BloomTest, SigmaInDegreesGivesTheSameBlurInDegreesAtTwoRenderScales) {
    const HmdProfile hmd = small_hmd(256, 256, kSquareFov, kSquareFov, 0.0f);
    Scene scene = glowing_square_scene({0.0f, 0.0f, -2.0f}, 0.02f, {40.0f, 40.0f, 40.0f});
    BloomEffect bloom;
    bloom.sigma_deg = 3.0f;
    bloom.taps = 31;  // uniform: ±15 texels, beyond ±4σ at both scales (σ = 3.1 and 1.5 texels)
    bloom.importance_sampled = false;
    for (const float scale : {1.0f, 0.5f}) {
        scene.effects.bloom.reset();
        const HdrFrame without = render_hdr_frame(ctx(), hmd, scene, StereoMode::TwoPass, scale);
        ASSERT_EQ(without.images.hdr_width, uint32_t(256 * scale));
        std::array<double, 2> variance{};
        for (const float sigma_deg : {1e-4f, bloom.sigma_deg}) {
            scene.effects.bloom = bloom;
            scene.effects.bloom->sigma_deg = sigma_deg;
            const HdrFrame with = render_hdr_frame(ctx(), hmd, scene, StereoMode::TwoPass, scale);
            variance[sigma_deg == bloom.sigma_deg] = added_variance_x(with, without, 0);
        }
        ASSERT_TRUE(std::isfinite(variance[0]) && std::isfinite(variance[1])) << "scale " << scale;
        const double measured_deg = std::atan(std::sqrt(variance[1] - variance[0])) * 180.0 / M_PI;
        EXPECT_NEAR(measured_deg, bloom.sigma_deg, 0.03 * bloom.sigma_deg) << "scale " << scale;
    }
}

// Luminance 0, 1e-9, 1e6 (the forward pass saturates it at the half-float maximum 65504)
// and a NaN radiance, at σ → 0 and σ wider than the image: the image after the glare is
// finite, black adds nothing, and the brightest light still blooms. The forward pass
// writes no NaN or Inf into hdr_color even for a NaN radiance, so the glare passes' own
// guards (sanitize_radiance in bloom_bright and on the composite's glare read) are not
// reached here: dropping both still passes (tried). NaNAndInfinityUpstream... below sends
// them straight into hdr_color.
TEST_F(BloomTest, ExtremeInputsGiveFiniteGlare) {
    const HmdProfile hmd = small_hmd(64, 64, kSquareFov, kSquareFov, 0.0f);
    const float nan = std::numeric_limits<float>::quiet_NaN();
    for (const float radiance : {0.0f, 1e-9f, 1e6f, nan}) {
        for (const float sigma_deg : {0.0f, 500.0f}) {
            Scene scene = glowing_square_scene({0.0f, 0.0f, -2.0f}, 0.3f, glm::vec3(radiance));
            scene.background = glm::vec3(0.0f);
            scene.effects.tonemap = TonemapEffect{};
            const HdrFrame without = render_hdr_frame(ctx(), hmd, scene, StereoMode::TwoPass);
            scene.effects.bloom = BloomEffect{};
            scene.effects.bloom->sigma_deg = sigma_deg;
            const HdrFrame with = render_hdr_frame(ctx(), hmd, scene, StereoMode::TwoPass);
            for (uint32_t eye = 0; eye < 2; ++eye) {
                for (float v : with.images.hdr[eye]) ASSERT_TRUE(std::isfinite(v)) << radiance << " σ " << sigma_deg;
                if (radiance < 1.0f || std::isnan(radiance)) {
                    EXPECT_EQ(added_energy(with, without, eye)[1], 0.0) << radiance << " σ " << sigma_deg;
                } else {
                    EXPECT_GT(added_energy(with, without, eye)[1], 1.0) << "σ " << sigma_deg;
                }
            }
        }
    }
}

// NaN, +Inf and −Inf in the first three columns of hdr_color (RGBA32F, the test source),
// a uniform colour above the threshold elsewhere: bloom_bright → blur_x → blur_y →
// composite, the renderer's passes. The image after the glare is finite everywhere, and
// away from the bad columns it equals the same chain on the plain uniform image: no NaN
// spreads through a weight-0 tap or a bilinear read.
TEST_F(BloomTest, NaNAndInfinityUpstreamGiveFiniteGlare) {
    constexpr uint32_t kSize = 48;
    const HmdProfile hmd = small_hmd(kSize, kSize, kSquareFov, kSquareFov, 0.0f);
    Scene scene;
    FrameResources frame(ctx(), scene);
    HdrSourcePass source(ctx(), frame);
    const BloomEffect bloom;
    vk::Image standin = make_sampled_standin(ctx());
    BloomBrightPass bright(ctx(), frame, "hdr_color", bloom, std::nullopt, standin.view());
    BloomBlurPass blur_x(ctx(), frame, bloom, BloomBlurPass::Axis::X), blur_y(ctx(), frame, bloom, BloomBlurPass::Axis::Y);
    CompositeGlare glare;
    glare.add = glare.hdr_output = true;
    CompositePass composite(ctx(), frame, "hdr_color", std::nullopt, VK_FORMAT_R32G32B32A32_SFLOAT, glare);
    RenderGraph graph(ctx());
    for (RenderPass* pass : std::initializer_list<RenderPass*>{&source, &bright, &blur_x, &blur_y, &composite})
        graph.add_pass(pass);
    graph.add_readback("hdr_color");
    graph.add_readback(kHdrEffectsImage);
    FrameExtents extents;
    extents.render_full = extents.panel = {kSize, kSize};
    graph.compile(extents, StereoMode::TwoPass);
    frame.update(eye_views(hmd, Pose{}), hmd, false, 1.0f, 1.0f);
    auto run = [&](uint32_t mode) {
        source.set(mode, glm::vec3(3.0f));
        GpuTimer timer(ctx(), 8);
        ctx().submit_and_wait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            graph.record(cmd, timer);
        });
        std::array<std::vector<float>, 2> input, output;
        for (uint32_t eye = 0; eye < 2; ++eye) {
            const std::vector<uint8_t> in = graph.readback("hdr_color", eye), out = graph.readback(kHdrEffectsImage, eye);
            input[eye].resize(in.size() / sizeof(float));
            std::memcpy(input[eye].data(), in.data(), in.size());
            for (size_t i = 0; i + 1 < out.size(); i += 2) {
                uint16_t half;
                std::memcpy(&half, &out[i], sizeof half);
                output[eye].push_back(glm::unpackHalf1x16(half));
            }
        }
        return std::pair{input, output};
    };
    const auto [plain_in, plain] = run(0);
    const auto [bad_in, bad] = run(2);
    ASSERT_TRUE(std::isnan(bad_in[0][0]) && std::isinf(bad_in[0][4])) << "the source really sends NaN and Inf";
    ASSERT_GT(plain[0][0], 3.0f) << "the uniform image blooms";
    for (uint32_t eye = 0; eye < 2; ++eye)
        for (uint32_t y = 0; y < kSize; ++y)
            for (uint32_t x = 0; x < kSize; ++x)
                for (uint32_t c = 0; c < 3; ++c) {
                    const size_t i = 4 * (size_t(y) * kSize + x) + c;
                    ASSERT_TRUE(std::isfinite(bad[eye][i])) << "eye " << eye << " at " << x << "," << y;
                    // σ = 0.8° is 0.15 texels here: from column 16 on, no tap reaches the bad columns.
                    if (x >= 16) {
                        ASSERT_EQ(bad[eye][i], plain[eye][i]) << "eye " << eye << " at " << x << "," << y;
                    }
                }
}

// A scene that does not ask for bloom or flare has none of their passes (and so no cost).
TEST_F(BloomTest, PassesExistOnlyWhenTheSceneAsks) {
    const HmdProfile hmd = small_hmd(32, 32, kSquareFov, kSquareFov);
    auto passes = [&](const Scene& scene) {
        RendererOptions options;
        options.distortion = false;
        return StereoRenderer(ctx(), hmd, scene, options).pass_names();
    };
    auto has = [](const std::vector<std::string>& names, const char* name) {
        return std::find(names.begin(), names.end(), name) != names.end();
    };
    Scene scene = glowing_square_scene({0.0f, 0.0f, -2.0f}, 0.1f, glm::vec3(5.0f));
    Light sun;
    scene.lights.push_back(sun);
    const std::vector<std::string> plain = passes(scene);
    for (const char* name : {"bloom_bright", "bloom_blur_x", "bloom_blur_y", "flare"}) EXPECT_FALSE(has(plain, name));
    scene.effects.bloom = BloomEffect{};
    const std::vector<std::string> bloom = passes(scene);
    for (const char* name : {"bloom_bright", "bloom_blur_x", "bloom_blur_y"}) EXPECT_TRUE(has(bloom, name));
    EXPECT_FALSE(has(bloom, "flare"));
    scene.effects.bloom.reset();
    scene.effects.flare = FlareEffect{};
    const std::vector<std::string> flare = passes(scene);
    EXPECT_TRUE(has(flare, "flare"));
    EXPECT_FALSE(has(flare, "bloom_bright"));
    scene.lights.clear();  // no directional light: nothing to flare
    EXPECT_FALSE(has(passes(scene), "flare"));
}

}  // namespace
}  // namespace parallax::testing
