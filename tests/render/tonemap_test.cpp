// Tone mapping with time-averaged adaptation (section 4.1 of the algorithms digest) on the
// real passes: the luminance meter, the exposure reduction and the composite, against CPU
// references of the digest's formulas computed here. Inputs are RGBA32F images from a test
// pass (tests/render/shaders/test_hdr_source.frag), so 1e-9 and 1e6 reach the chain; the
// composite writes its sRGB-encoded values in float so they can be compared to 1e-3.
#include <cmath>
#include <cstring>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"
#include "render/passes/composite_pass.hpp"
#include "render/passes/exposure_pass.hpp"
#include "render/passes/fullscreen_pass.hpp"
#include "render/passes/luminance_pass.hpp"
#include "render/stereo_views.hpp"
#include "tests/render/hdr_source_pass.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

constexpr double kDelta = 1e-12;  // δ of shaders/tonemap.glsl

double xyz_luminance(double r, double g, double b) { return (0.176 * r + 0.812 * g + 0.010 * b) / 0.176; }

// Y' = exp(mean(log(δ + Y))) over the pixels of both eyes together.
double geometric_mean(const std::array<std::vector<float>, 2>& eyes) {
    double sum = 0.0;
    size_t count = 0;
    for (const auto& rgba : eyes)
        for (size_t i = 0; i < rgba.size(); i += 4) {
            sum += std::log(kDelta + xyz_luminance(rgba[i], rgba[i + 1], rgba[i + 2]));
            ++count;
        }
    return std::exp(sum / double(count));
}

// The digest's steps 3–5 for one channel, before the display's clamp to [0, 1].
double tone_mapped(double channel, double r, double g, double b, double adapted, const TonemapEffect& t) {
    const double y = 0.176 * r + 0.812 * g + 0.010 * b;  // un-normalised, for the colour scaling
    if (y <= 0.0) return 0.0;
    const double relative = t.key * xyz_luminance(r, g, b) / adapted;
    const double display = relative * (1.0 + relative / (double(t.white) * t.white)) / (1.0 + relative);
    return channel * display / y;
}

double uniform_display_luminance(const TonemapEffect& t) {
    const double a = t.key, w = t.white;
    return a * (1.0 + a / (w * w)) / (1.0 + a);
}

double srgb_decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

std::vector<float> as_floats(const std::vector<uint8_t>& bytes) {
    std::vector<float> out(bytes.size() / sizeof(float));
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
}

struct ChainOutput {
    std::array<std::vector<float>, 2> input, display;  // RGBA, display: linear (sRGB decoded)
    float frame_luminance = 0.0f, adapted_luminance = 0.0f;
};

// source -> luminance -> exposure -> composite, the renderer's tone-mapping passes.
struct ToneMapChain {
    ToneMapChain(vk::VulkanContext& ctx, const TonemapEffect& tonemap, StereoMode mode, uint32_t width = 24,
                 uint32_t height = 12)
        : ctx_(ctx),
          hmd_(small_hmd(width, height, {-0.5f, 0.5f, 0.5f, -0.5f}, {-0.5f, 0.5f, 0.5f, -0.5f})),
          frame_(ctx, scene_),
          source(ctx, frame_),
          luminance_(ctx, frame_, "hdr_color", tonemap.center_weight),
          exposure(ctx, tonemap),
          composite_(ctx, frame_, "hdr_color", tonemap, VK_FORMAT_R32G32B32A32_SFLOAT),
          graph(ctx) {
        for (RenderPass* pass : std::initializer_list<RenderPass*>{&source, &luminance_, &exposure, &composite_})
            graph.add_pass(pass);
        graph.add_readback("hdr_color");
        graph.add_readback("display_color");
        graph.add_readback("exposure");
        FrameExtents extents;
        extents.render_full = extents.panel = {width, height};
        graph.compile(extents, mode);
        frame_.update(eye_views(hmd_, Pose{}), hmd_, false, 1.0f, 1.0f);
    }

    ChainOutput run(double dt_s = 0.0) {
        exposure.set_frame_time({dt_s});
        GpuTimer timer(ctx_, 8);
        ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            graph.record(cmd, timer);
        });
        ChainOutput out;
        for (uint32_t eye = 0; eye < 2; ++eye) {
            out.input[eye] = as_floats(graph.readback("hdr_color", eye));
            out.display[eye] = as_floats(graph.readback("display_color", eye));
            for (float& v : out.display[eye]) v = float(srgb_decode(v));
        }
        const std::vector<float> texel = as_floats(graph.readback("exposure"));
        out.frame_luminance = texel[0];
        out.adapted_luminance = texel[1];
        return out;
    }

    vk::VulkanContext& ctx_;
    HmdProfile hmd_;
    Scene scene_;
    FrameResources frame_;
    HdrSourcePass source;
    LuminancePass luminance_;
    ExposurePass exposure;
    CompositePass composite_;
    RenderGraph graph;
};

// Largest |output − reference| over both eyes, each channel after the display's clamp.
double worst_error(const ChainOutput& out, double adapted, const TonemapEffect& t) {
    double worst = 0.0;
    for (uint32_t eye = 0; eye < 2; ++eye)
        for (size_t i = 0; i < out.input[eye].size(); i += 4) {
            const float* in = &out.input[eye][i];
            for (int c = 0; c < 3; ++c) {
                const double expected = std::clamp(tone_mapped(in[c], in[0], in[1], in[2], adapted, t), 0.0, 1.0);
                worst = std::max(worst, std::abs(out.display[eye][i + c] - expected));
            }
        }
    return worst;
}

class ToneMapTest : public VulkanTest {};

// A uniform grey image whose (un-normalised) luminance is Y maps to D = α(1 + α/Y_w²)/(1 + α)
// on every channel, for any Y: the meter reads Y itself, so Y_r = α.
TEST_F(ToneMapTest, AUniformImageOfAnyLuminanceMapsToTheKeysDisplayLuminance) {
    const bool multiview_ok = multiview_renders_correctly(ctx());
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        const TonemapEffect t;
        ToneMapChain chain(ctx(), t, mode);
        const double expected = uniform_display_luminance(t);
        for (double y : {1e-9, 1e-3, 1.0, 1e3, 1e6}) {
            chain.source.set(0, glm::vec3(float(y / 0.998)));
            chain.graph.reset_history();  // each image a first frame: adapted = metered
            const ChainOutput out = chain.run();
            if (mode == StereoMode::Multiview && !multiview_ok) continue;  // ran, validation on
            for (uint32_t eye = 0; eye < 2; ++eye)
                for (size_t i = 0; i < out.display[eye].size(); i += 4)
                    for (int c = 0; c < 3; ++c)
                        ASSERT_NEAR(out.display[eye][i + c], expected, 1e-3) << "Y " << y << " " << to_string(mode);
        }
        chain.source.set(0, glm::vec3(0.0f));  // black stays black (and finite)
        chain.graph.reset_history();
        const ChainOutput black = chain.run();
        if (mode == StereoMode::Multiview && !multiview_ok) continue;
        for (float v : black.display[1]) ASSERT_TRUE(std::isfinite(v));
        EXPECT_EQ(black.display[1][0], 0.0f);
        EXPECT_GT(black.frame_luminance, 0.0f);
    }
}

TEST_F(ToneMapTest, ConstantAndGradientImagesMatchTheFormula) {
    TonemapEffect t;
    t.key = 0.3f;
    t.white = 2.5f;
    const bool multiview_ok = multiview_renders_correctly(ctx());
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        ToneMapChain chain(ctx(), t, mode);
        chain.source.set(0, glm::vec3(2.0f, 0.5f, 0.1f));
        ChainOutput out = chain.run();
        if (mode == StereoMode::Multiview && !multiview_ok) continue;  // ran, validation on
        double mean = geometric_mean(out.input);
        EXPECT_NEAR(out.frame_luminance / mean, 1.0, 1e-4);
        EXPECT_LT(worst_error(out, mean, t), 1e-3) << to_string(mode);

        // A ramp over 14 e-folds, coloured, reversed in the right eye: the meter must count
        // both eyes' pixels (one value), and each pixel's hue is kept by RGB · D / Y.
        chain.source.set(1, glm::vec3(1.0f, 0.6f, 0.3f), -7.0f, 7.0f);
        chain.graph.reset_history();  // a new first frame
        out = chain.run();
        mean = geometric_mean(out.input);
        EXPECT_NEAR(out.frame_luminance / mean, 1.0, 1e-4);
        EXPECT_EQ(out.adapted_luminance, out.frame_luminance) << "the first frame adapts at once";
        EXPECT_LT(worst_error(out, mean, t), 1e-3) << to_string(mode);
    }
}

TEST_F(ToneMapTest, NanAndInfinityUpstreamGiveFiniteOutput) {
    ToneMapChain chain(ctx(), TonemapEffect{}, StereoMode::TwoPass);
    chain.source.set(2, glm::vec3(0.5f));
    const ChainOutput out = chain.run();
    EXPECT_TRUE(std::isnan(out.input[0][0])) << "the source really sends NaN";
    EXPECT_TRUE(std::isinf(out.input[0][4]));
    EXPECT_TRUE(std::isfinite(out.frame_luminance));
    EXPECT_GT(out.frame_luminance, 0.0f);
    for (uint32_t eye = 0; eye < 2; ++eye)
        for (float v : out.display[eye]) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
}

// A bright disc at the centre of a dark image: the centre-weighted meter reads closer to
// the disc's luminance than the plain mean, which the dark surround dominates.
TEST_F(ToneMapTest, CentreWeightMetersTheGazeArea) {
    TonemapEffect t;
    ToneMapChain whole(ctx(), t, StereoMode::TwoPass, 48, 48);
    t.center_weight = 1.0f;
    ToneMapChain centre(ctx(), t, StereoMode::TwoPass, 48, 48);
    for (ToneMapChain* chain : {&whole, &centre}) chain->source.set(3, glm::vec3(1.0f), -4.0f, 2.0f);
    const ChainOutput a = whole.run(), b = centre.run();
    EXPECT_NEAR(a.frame_luminance / geometric_mean(a.input), 1.0, 1e-4) << "weight 0 is the plain mean";
    const double disc = xyz_luminance(1, 1, 1) * std::exp(2.0);
    EXPECT_GT(b.frame_luminance, 2.0 * a.frame_luminance);
    EXPECT_LT(b.frame_luminance, disc);
}

TEST_F(ToneMapTest, PercentileClippingIsOffByDefaultAndLeavesOutTheExtremes) {
    TonemapEffect t;
    ToneMapChain plain(ctx(), t, StereoMode::TwoPass);
    t.clip_percentiles = std::array<float, 2>{0.0f, 50.0f};
    ToneMapChain clipped(ctx(), t, StereoMode::TwoPass);
    for (ToneMapChain* chain : {&plain, &clipped}) chain->source.set(1, glm::vec3(1.0f), -6.0f, 6.0f);
    const ChainOutput a = plain.run(), b = clipped.run();
    EXPECT_NEAR(a.frame_luminance / geometric_mean(a.input), 1.0, 1e-4);
    EXPECT_LT(b.frame_luminance, 0.5 * a.frame_luminance) << "the bright half is left out";
}

// Y'_t = Y'_{t−1} + (Y'_now − Y'_{t−1})(1 − exp(−Δt/τ)) on the GPU, stepped directly.
TEST_F(ToneMapTest, DeltaTimeZeroChangesNothing) {
    ToneMapChain chain(ctx(), TonemapEffect{}, StereoMode::TwoPass);
    chain.source.set(0, glm::vec3(0.1f));
    const float first = chain.run(0.0).adapted_luminance;
    chain.source.set(0, glm::vec3(10.0f));
    const ChainOutput still = chain.run(0.0);
    EXPECT_EQ(still.adapted_luminance, first);
    EXPECT_GT(still.frame_luminance, 50.0f * first);
    EXPECT_GT(chain.run(1.0 / 90.0).adapted_luminance, first);
}

}  // namespace
}  // namespace parallax::testing
