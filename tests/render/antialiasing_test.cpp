// Anti-aliasing (docs/rendering.md, "Anti-aliasing") on real lavapipe pixels: MSAA edge
// coverage against the exact area of a tilted quad in each pixel, the depth resolve at
// silhouettes, counts the device lacks refused, alpha to coverage.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "base/input_error.hpp"
#include "render/graph/render_graph.hpp"
#include "runtime/antialiasing_knobs.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

constexpr uint32_t kSize = 64;
constexpr float kTanHalfFov = 0.5f;
constexpr float kQuadDistance = 2.0f;
constexpr float kQuadSide = 1.2f;
// Tilted off the pixel grid, near enough to the axes that the standard 4× pattern (four
// distinct rows and columns) estimates a straight edge's area within 1/8 (at 45° it errs by
// up to 1/4: a property of the pattern, docs/rendering.md).
constexpr float kTiltRad = 0.17f;

using Polygon = std::vector<glm::dvec2>;

HmdProfile quad_hmd() {
    const float a = std::atan(kTanHalfFov);
    return small_hmd(kSize, kSize, {-a, a, a, -a}, {-a, a, a, -a}, 0.0f);
}

// A black square tilted by kTiltRad about the view axis, kQuadDistance in front of a head at the
// origin, on a white background (no lights: the square is exactly black).
Scene tilted_quad_scene() {
    Scene scene;
    add_emissive_square(scene, glm::vec3(0.0f, 0.0f, -kQuadDistance), kQuadSide, glm::vec3(0.0f));
    scene.instances.back().world = glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -kQuadDistance)),
                                               kTiltRad, glm::vec3(0.0f, 0.0f, 1.0f));
    scene.background = glm::vec3(1.0f);
    return scene;
}

// The square's corners in pixel coordinates (x right, y down from the top row), as the
// symmetric projection puts them.
Polygon quad_in_pixels() {
    Polygon corners;
    const double h = 0.5 * kQuadSide, c = std::cos(kTiltRad), s = std::sin(kTiltRad);
    for (const auto& [x, y] : {std::pair{-h, -h}, std::pair{h, -h}, std::pair{h, h}, std::pair{-h, h}}) {
        const double wx = c * x - s * y, wy = s * x + c * y;
        const double nx = wx / kQuadDistance / kTanHalfFov, ny = wy / kQuadDistance / kTanHalfFov;
        corners.push_back({(0.5 + 0.5 * nx) * kSize, (0.5 - 0.5 * ny) * kSize});
    }
    return corners;
}

// Sutherland–Hodgman against one axis-aligned half-plane: keep where sign·(p[axis] − bound) ≥ 0.
Polygon clip(const Polygon& in, int axis, double bound, double sign) {
    Polygon out;
    for (size_t i = 0; i < in.size(); ++i) {
        const glm::dvec2 a = in[i], b = in[(i + 1) % in.size()];
        const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
        if (da >= 0) out.push_back(a);
        if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
    }
    return out;
}

double area(const Polygon& p) {
    double twice = 0.0;
    for (size_t i = 0; i < p.size(); ++i) twice += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
    return 0.5 * std::abs(twice);
}

// The exact fraction of pixel (col, row) the polygon covers.
double pixel_coverage(const Polygon& quad, int col, int row) {
    Polygon p = clip(clip(quad, 0, col, 1.0), 0, col + 1.0, -1.0);
    p = clip(clip(p, 1, row, 1.0), 1, row + 1.0, -1.0);
    return p.size() < 3 ? 0.0 : area(p);
}

bool inside(const Polygon& quad, glm::dvec2 point) {
    for (size_t i = 0; i < quad.size(); ++i) {
        const glm::dvec2 e = quad[(i + 1) % quad.size()] - quad[i], d = point - quad[i];
        if (e.x * d.y - e.y * d.x > 0.0) return false;  // the corners run clockwise on screen (y down)
    }
    return true;
}

// Pixels one edge crosses, away from the corners (where the straight-edge bound holds).
std::vector<std::pair<int, int>> edge_pixels(const Polygon& quad) {
    std::vector<std::pair<int, int>> pixels;
    for (int row = 0; row < int(kSize); ++row)
        for (int col = 0; col < int(kSize); ++col) {
            const double a = pixel_coverage(quad, col, row);
            if (a < 0.01 || a > 0.99) continue;
            bool near_corner = false;
            for (const glm::dvec2& c : quad) near_corner |= glm::length(c - glm::dvec2(col + 0.5, row + 0.5)) < 2.0;
            if (!near_corner) pixels.push_back({col, row});
        }
    return pixels;
}

bool inside(const Polygon& quad, glm::dvec2 point);

// Standard sample locations (Vulkan spec, "Standard sample locations"), sample 0 first.
const glm::dvec2 kStandard4[4] = {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};

// The share of the standard sample locations of a pixel that the polygon covers.
double pattern_coverage(const Polygon& quad, int col, int row, uint32_t samples) {
    if (samples == 1) return inside(quad, glm::dvec2(col + 0.5, row + 0.5)) ? 1.0 : 0.0;
    int n = 0;
    for (const glm::dvec2& s : kStandard4) n += inside(quad, glm::dvec2(col, row) + s);
    return n / 4.0;
}

RendererOptions options_for(StereoMode mode, uint32_t samples) {
    RendererOptions options;
    options.stereo = mode;
    options.hdr_output = true;
    options.depth_output = true;
    options.distortion = false;
    options.msaa = samples;
    return options;
}

// The eyes judged in `mode`: both, except multiview's view 1 where the device renders it wrongly.
std::vector<int> judged_eyes(vk::VulkanContext& ctx, StereoMode mode) {
    if (mode == StereoMode::Multiview && multiview_view1_skip_reason(ctx)) return {0};
    return {0, 1};
}

class AntialiasingTest : public VulkanTest {};

// Each edge pixel's resolved coverage is exactly the share of the device's sample
// locations inside the edge, and so within 1/(2·samples) of the exact area on average.
// Per pixel that bound holds only for edges along the pixel grid: the standard 4× pattern's
// worst error for a straight edge is 0.15 at 4°, 0.19 at 10°, 0.30 at 25° (docs/rendering.md
// "Anti-aliasing"), a property of the pattern, which this test therefore checks exactly.
TEST_F(AntialiasingTest, EdgeCoverageMatchesTheSampleLocationsAndTheAreaOnAverage) {
    if (!ctx().properties().limits.standardSampleLocations)
        GTEST_SKIP() << "the device does not use the standard sample locations";
    const Scene scene = tilted_quad_scene();
    const Polygon quad = quad_in_pixels();
    const auto pixels = edge_pixels(quad);
    ASSERT_GT(pixels.size(), 60u);
    const std::vector<uint32_t> counts = supported_sample_counts(ctx());
    ASSERT_GE(counts.size(), 2u) << "only one sample count: nothing multisampled to test";
    for (uint32_t samples : counts)
        if (samples != 1 && samples != 4) GTEST_SKIP() << "the expected coverage knows the 1× and 4× patterns only";
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        std::map<uint32_t, double> mean_error;
        for (uint32_t samples : counts) {
            SCOPED_TRACE(std::string(to_string(mode)) + ", " + std::to_string(samples) + " samples");
            const StereoImages images = render_once(ctx(), quad_hmd(), scene, Pose{}, options_for(mode, samples));
            ASSERT_EQ(images.hdr_width, kSize);
            for (int eye : judged_eyes(ctx(), mode)) {
                double mean = 0.0, worst = 0.0;
                for (const auto& [col, row] : pixels) {
                    const double coverage = 1.0 - images.hdr[eye][4 * (size_t(row) * kSize + col)];
                    // Half-float storage adds at most 2^-11 relative.
                    EXPECT_NEAR(coverage, pattern_coverage(quad, col, row, samples), 1e-3)
                        << "eye " << eye << ", pixel " << col << "," << row;
                    const double error = std::abs(coverage - pixel_coverage(quad, col, row));
                    mean += error / pixels.size();
                    worst = std::max(worst, error);
                }
                EXPECT_LE(mean, 1.0 / (2.0 * samples)) << "eye " << eye;
                if (samples == 1) {
                    EXPECT_LE(worst, 0.5 + 1e-3) << "eye " << eye;
                }
                if (eye == 0) mean_error[samples] = mean;
                std::printf("%s, %u samples, eye %d: edge coverage error mean %.4f, worst %.4f (%zu pixels)\n",
                            to_string(mode), samples, eye, mean, worst, pixels.size());
                // Away from the edges: the quad's inside exactly black, the background white.
                EXPECT_EQ(images.hdr[eye][4 * (size_t(kSize / 2) * kSize + kSize / 2)], 0.0f);
                EXPECT_EQ(images.hdr[eye][0], 1.0f);
            }
        }
        EXPECT_LT(mean_error.at(4), 0.5 * mean_error.at(1)) << to_string(mode);
    }
}

// Where a near surface's silhouette crosses a far one, the resolved depth is a depth one of
// the two really has (never an average that belongs to neither, which would put the depth
// of field's or motion blur's edge in mid-air): the nearest covering sample's with MAX, sample 0's
// with SAMPLE_ZERO (lavapipe) — decided by the sample positions against the exact edge.
TEST_F(AntialiasingTest, DepthResolveKeepsASurfacesDepthAtSilhouettes) {
    const std::vector<uint32_t> counts = supported_sample_counts(ctx());
    if (counts.back() == 1) GTEST_SKIP() << "the device has no multisampling";
    if (!ctx().properties().limits.standardSampleLocations || counts.back() != 4)
        GTEST_SKIP() << "the expected depths assume 4 standard sample locations (this device's largest count is "
                     << counts.back() << ")";
    Scene scene = tilted_quad_scene();
    add_emissive_square(scene, glm::vec3(0.0f, 0.0f, -6.0f), 20.0f, glm::vec3(1.0f));  // the far wall
    const Polygon quad = quad_in_pixels();
    const glm::dvec2* kSamples = kStandard4;
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer renderer(ctx(), quad_hmd(), scene, options_for(mode, 4));
        renderer.render(Pose{});
        const StereoImages images = renderer.read_back();
        const bool max = renderer.depth_resolve_mode() == VK_RESOLVE_MODE_MAX_BIT;
        for (int eye : judged_eyes(ctx(), mode)) {
            const std::vector<float>& depth = images.depth[eye];
            const float near = depth[size_t(kSize / 2) * kSize + kSize / 2], far = depth[0];
            ASSERT_GT(near, far);
            int checked = 0;
            for (const auto& [col, row] : edge_pixels(quad)) {
                bool covered = false;
                for (int s = 0; s < (max ? 4 : 1); ++s)
                    covered |= inside(quad, glm::dvec2(col, row) + kSamples[s]);
                // Samples within 1e-3 px of the edge could go either way.
                bool ambiguous = false;
                for (int s = 0; s < 4; ++s)
                    for (glm::dvec2 d : {glm::dvec2(1e-3, 0), glm::dvec2(-1e-3, 0), glm::dvec2(0, 1e-3), glm::dvec2(0, -1e-3)})
                        ambiguous |= inside(quad, glm::dvec2(col, row) + kSamples[s] + d) !=
                                     inside(quad, glm::dvec2(col, row) + kSamples[s]);
                if (ambiguous) continue;
                EXPECT_EQ(depth[size_t(row) * kSize + col], covered ? near : far)
                    << "eye " << eye << ", pixel " << col << "," << row << " (" << to_string(renderer.depth_resolve_mode())
                    << ")";
                ++checked;
            }
            EXPECT_GT(checked, 60);
        }
    }
}

// A MASK material over the whole quad whose alpha rises linearly across it (a 64×64 texture,
// α = (x + y/4) / 80 at texel (x, y)): alpha to coverage turns each pixel's alpha into a
// number of covered samples, so the resolved coverage takes only the values k / samples,
// crosses ½ where alpha crosses the cutoff, and is none or full a pixel's alpha change away.
Scene masked_gradient_scene() {
    Scene scene = tilted_quad_scene();
    scene.instances.back().world = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, 0.0f, -kQuadDistance));
    for (size_t i = scene.vertices.size() - 4; i < scene.vertices.size(); ++i) {
        const glm::vec3 p = scene.vertices[i].position;
        scene.vertices[i].uv = glm::vec2(p.x > 0 ? 1.0f : 0.0f, p.y > 0 ? 0.0f : 1.0f);  // v down the image
    }
    TextureImage image{64, 64, std::vector<uint8_t>(64 * 64 * 4, 0)};
    for (uint32_t y = 0; y < 64; ++y)
        for (uint32_t x = 0; x < 64; ++x) image.rgba8[4 * (y * 64 + x) + 3] = uint8_t(std::lround(255.0 * (x + 0.25 * y) / 80.0));
    scene.images.push_back(image);
    Texture texture;
    texture.image = 0;
    texture.srgb = true;
    texture.wrap_s = texture.wrap_t = WrapMode::ClampToEdge;
    scene.textures.push_back(texture);
    Material& m = scene.materials.back();
    m.alpha_mode = AlphaMode::Mask;
    m.alpha_cutoff = 0.5f;
    m.base_color_texture = 0;
    return scene;
}

// The texture's alpha at a pixel centre of the quad (linear in u and v, as its texels are).
double masked_alpha(int col, int row) {
    const double half = 0.5 * kQuadSide / kQuadDistance / kTanHalfFov * 0.5 * kSize;  // quad half-size, pixels
    const double u = (col + 0.5 - (0.5 * kSize - half)) / (2.0 * half), v = (row + 0.5 - (0.5 * kSize - half)) / (2.0 * half);
    return ((64.0 * u - 0.5) + 0.25 * (64.0 * v - 0.5)) / 80.0;
}

TEST_F(AntialiasingTest, AlphaToCoverageStepsInOneOverSamplesAndKeepsTheCutoff) {
    const std::vector<uint32_t> counts = supported_sample_counts(ctx());
    if (counts.back() == 1) GTEST_SKIP() << "the device has no multisampling";
    const Scene scene = masked_gradient_scene();
    const uint32_t samples = counts.back();
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer renderer(ctx(), quad_hmd(), scene, options_for(mode, samples));
        EXPECT_TRUE(renderer.alpha_to_coverage());
        renderer.render(Pose{});
        const StereoImages images = renderer.read_back();
        // dα/dx per pixel: 64/80 across the quad's width in pixels.
        const double alpha_step = (64.0 / 80.0) / (kQuadSide / (kQuadDistance * kTanHalfFov) * 0.5 * kSize);
        const double alpha_width = alpha_step * 1.25;  // fwidth: |dα/dx| + |dα/dy|
        for (int eye : judged_eyes(ctx(), mode)) {
            std::set<int> partial_levels;
            int checked = 0;
            for (int row = 16; row < 48; ++row)
                for (int col = 16; col < 48; ++col) {
                    const double coverage = 1.0 - images.hdr[eye][4 * (size_t(row) * kSize + col)];
                    const double level = coverage * samples;
                    EXPECT_NEAR(level, std::round(level), samples * 2e-3) << "eye " << eye << ", pixel " << col << "," << row;
                    if (std::round(level) > 0 && std::round(level) < samples) partial_levels.insert(int(std::round(level)));
                    const double a = masked_alpha(col, row);
                    // A pixel's alpha change beyond the cutoff (and a margin for 8-bit texels and mips).
                    if (a < 0.5 - 1.5 * alpha_width) {
                        EXPECT_EQ(coverage, 0.0) << col << "," << row << " alpha " << a;
                    }
                    if (a > 0.5 + 1.5 * alpha_width) {
                        EXPECT_EQ(coverage, 1.0) << col << "," << row << " alpha " << a;
                    }
                    ++checked;
                }
            // The cutoff's crossing wanders across the rows: more than one partial level shows.
            EXPECT_GE(partial_levels.size(), 2u) << "eye " << eye;
            EXPECT_EQ(checked, 32 * 32);
        }
    }
}

// The FXAA-class filter on the display image: a flat image (and contrast below its
// threshold) passes unchanged; a hard edge is softened towards the edge's coverage.
RendererOptions panel_options(StereoMode mode) {
    RendererOptions options = options_for(mode, 1);
    options.hdr_output = false;
    options.depth_output = false;
    return options;
}

TEST_F(AntialiasingTest, PostFilterLeavesAFlatImageUnchanged) {
    Scene scene;
    // A square 0.01 brighter than the grey around it: luma contrast ≈ 0.01 in sRGB, under the threshold.
    add_emissive_square(scene, glm::vec3(0.0f, 0.0f, -kQuadDistance), kQuadSide, glm::vec3(0.21f));
    scene.background = glm::vec3(0.2f);
    Scene filtered = scene;
    filtered.antialiasing.post = PostFilter::Fxaa;
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer plain_renderer(ctx(), quad_hmd(), scene, panel_options(mode));
        plain_renderer.render(Pose{});
        const StereoImages plain = plain_renderer.read_back();
        StereoRenderer fxaa_renderer(ctx(), quad_hmd(), filtered, panel_options(mode));
        const auto passes = fxaa_renderer.pass_names();
        EXPECT_NE(std::find(passes.begin(), passes.end(), "fxaa"), passes.end());
        fxaa_renderer.render(Pose{});
        const StereoImages fxaa = fxaa_renderer.read_back();
        EXPECT_NE(plain.panel[0][4 * (32 * kSize + 32)], plain.panel[0][0]) << "the square is not there";
        for (int eye : judged_eyes(ctx(), mode)) EXPECT_EQ(max_channel_difference(plain.panel[eye], fxaa.panel[eye]), 0);
    }
}

double srgb_encode(double linear) {
    return linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

TEST_F(AntialiasingTest, PostFilterSoftensAHardEdge) {
    Scene scene = tilted_quad_scene();
    Scene filtered = scene;
    filtered.antialiasing.post = PostFilter::Fxaa;
    const Polygon quad = quad_in_pixels();
    const auto pixels = edge_pixels(quad);
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        const StereoImages plain = render_once(ctx(), quad_hmd(), scene, Pose{}, panel_options(mode));
        const StereoImages fxaa = render_once(ctx(), quad_hmd(), filtered, Pose{}, panel_options(mode));
        for (int eye : judged_eyes(ctx(), mode)) {
            int plain_partial = 0, fxaa_partial = 0;
            double plain_error = 0.0, fxaa_error = 0.0;
            for (const auto& [col, row] : pixels) {
                const size_t i = 4 * (size_t(row) * kSize + col);
                const double expected = 255.0 * srgb_encode(1.0 - pixel_coverage(quad, col, row));
                plain_partial += plain.panel[eye][i] != 0 && plain.panel[eye][i] != 255;
                fxaa_partial += fxaa.panel[eye][i] != 0 && fxaa.panel[eye][i] != 255;
                plain_error += std::abs(plain.panel[eye][i] - expected) / pixels.size();
                fxaa_error += std::abs(fxaa.panel[eye][i] - expected) / pixels.size();
            }
            EXPECT_EQ(plain_partial, 0) << "eye " << eye << ": one sample per pixel is all or nothing";
            EXPECT_GT(fxaa_partial, int(pixels.size() / 2)) << "eye " << eye;
            EXPECT_LT(fxaa_error, 0.7 * plain_error) << "eye " << eye << " (in display code values)";
            // Far from the edges nothing changes.
            EXPECT_EQ(fxaa.panel[eye][4 * (32 * kSize + 32)], 0);
            EXPECT_EQ(fxaa.panel[eye][0], 255);
        }
    }
}

bool runs_pass(const StereoRenderer& renderer, const char* pass) {
    const auto passes = renderer.pass_names();
    return std::find(passes.begin(), passes.end(), pass) != passes.end();
}

// The governor's MSAA knob (runtime/antialiasing_knobs.hpp): its levels are the device's
// counts up to the start, dearest first; a level takes effect at the next frame (not
// before: a frame half rendered keeps its graph), and the frame is then the one a renderer
// built at that count draws, bit for bit, both ways.
TEST_F(AntialiasingTest, TheMsaaKnobRendersAsARendererBuiltAtItsCount) {
    const Scene scene = tilted_quad_scene();
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        const StereoImages one = render_once(ctx(), quad_hmd(), scene, Pose{}, panel_options(mode));
        RendererOptions four_options = panel_options(mode);
        four_options.msaa = 4;
        StereoRenderer renderer(ctx(), quad_hmd(), scene, four_options);
        renderer.render(Pose{});
        const StereoImages four = renderer.read_back();
        EXPECT_FALSE(renderer.display_from_forward()) << "multisampled: through the composite";
        MsaaKnob knob(renderer, supported_sample_counts(ctx()), 4);
        ASSERT_EQ(knob.level_count(), 2);  // lavapipe: 4, 1
        EXPECT_EQ(knob.samples(0), 4u);
        knob.set_level(1);
        EXPECT_EQ(renderer.msaa_samples(), 4u) << "applied before the next frame";
        renderer.render(Pose{});
        EXPECT_EQ(renderer.msaa_samples(), 1u);
        EXPECT_TRUE(renderer.display_from_forward()) << "one sample: the forward pass writes the display image";
        const StereoImages lowered = renderer.read_back();
        knob.set_level(0);
        renderer.render(Pose{});
        const StereoImages raised = renderer.read_back();
        for (int eye : judged_eyes(ctx(), mode)) {
            EXPECT_GT(max_channel_difference(one.panel[eye], four.panel[eye]), 0) << "eye " << eye << ": MSAA changes the edge";
            EXPECT_EQ(max_channel_difference(one.panel[eye], lowered.panel[eye]), 0) << "eye " << eye;
            EXPECT_EQ(max_channel_difference(four.panel[eye], raised.panel[eye]), 0) << "eye " << eye;
        }
    }
}

// The post-filter knob: off, the graph culls the fxaa pass (the panel reads composite's
// image) and the frame is the unfiltered scene's; on again, the filtered one's.
TEST_F(AntialiasingTest, ThePostFilterKnobDropsTheFilterFromTheGraph) {
    const Scene scene = tilted_quad_scene();
    Scene filtered = scene;
    filtered.antialiasing.post = PostFilter::Fxaa;
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        const StereoImages plain = render_once(ctx(), quad_hmd(), scene, Pose{}, panel_options(mode));
        StereoRenderer renderer(ctx(), quad_hmd(), filtered, panel_options(mode));
        renderer.render(Pose{});
        const StereoImages fxaa = renderer.read_back();
        PostFilterKnob knob(renderer, renderer.post_filter());
        ASSERT_EQ(knob.level_count(), 2);
        knob.set_level(1);
        renderer.render(Pose{});
        EXPECT_FALSE(runs_pass(renderer, "fxaa"));
        EXPECT_EQ(renderer.post_filter(), PostFilter::None);
        const StereoImages off = renderer.read_back();
        knob.set_level(0);
        renderer.render(Pose{});
        EXPECT_TRUE(runs_pass(renderer, "fxaa"));
        const StereoImages on = renderer.read_back();
        for (int eye : judged_eyes(ctx(), mode)) {
            EXPECT_GT(max_channel_difference(plain.panel[eye], fxaa.panel[eye]), 0) << "eye " << eye;
            EXPECT_EQ(max_channel_difference(plain.panel[eye], off.panel[eye]), 0) << "eye " << eye;
            EXPECT_EQ(max_channel_difference(fxaa.panel[eye], on.panel[eye]), 0) << "eye " << eye;
        }
    }
    StereoRenderer unfiltered(ctx(), quad_hmd(), scene, panel_options(StereoMode::TwoPass));
    EXPECT_EQ(PostFilterKnob(unfiltered, unfiltered.post_filter()).level_count(), 1) << "nothing to lower";
    EXPECT_THROW(unfiltered.set_post_filter(PostFilter::Fxaa), std::logic_error);
}

// Specular AA under a slow head turn: a glossy metal sphere whose highlight is narrower than
// a pixel, lit by one light, nothing else in view. The turn only slides the image (the eye
// does not move), so the highlight's energy in the image should stay put; a sub-pixel
// highlight instead flickers as its peak falls on and off pixel centres. The relative
// frame-to-frame change of that energy must drop with specular AA on (docs/rendering.md
// "Anti-aliasing" has the figures).
// A tangent-space normal map of bumps: `bumps` sine ridges around and over the sphere,
// tilting the normal by up to atan(0.35) ≈ 19°, finer than a pixel at the test's 64² eye.
int add_bump_normal_map(Scene& scene, int bumps) {
    TextureImage image;
    image.width = 512;
    image.height = 256;
    for (uint32_t y = 0; y < image.height; ++y)
        for (uint32_t x = 0; x < image.width; ++x) {
            const double u = (x + 0.5) / image.width, v = (y + 0.5) / image.height;
            const glm::dvec3 n = glm::normalize(glm::dvec3(0.35 * std::sin(2.0 * M_PI * bumps * u),
                                                           0.35 * std::sin(2.0 * M_PI * bumps * 0.5 * v), 1.0));
            for (int c = 0; c < 3; ++c) image.rgba8.push_back(uint8_t(std::lround((0.5 * n[c] + 0.5) * 255.0)));
            image.rgba8.push_back(255);
        }
    scene.images.push_back(std::move(image));
    Texture texture;
    texture.image = int(scene.images.size()) - 1;
    scene.textures.push_back(texture);
    return int(scene.textures.size()) - 1;
}

double highlight_flicker(vk::VulkanContext& ctx, bool specular_aa, double* mean_energy, bool normal_mapped = false) {
    Scene scene;
    Material glossy;
    glossy.base_color_factor = glm::vec4(1.0f);
    glossy.metallic_factor = 1.0f;
    glossy.roughness_factor = 0.06f;
    if (normal_mapped) glossy.normal_texture = add_bump_normal_map(scene, 96);
    add_sphere(scene, glm::vec3(0.0f), 1.0f, glossy);
    Light light;
    light.direction = glm::normalize(glm::vec3(-0.4f, -0.5f, -1.0f));
    light.intensity = 1.0f;
    scene.lights.push_back(light);
    scene.antialiasing = Antialiasing{};
    scene.antialiasing.specular = specular_aa;
    StereoRenderer renderer(ctx, SphereView::hmd(), scene, SphereView::options());
    std::vector<double> energy;
    for (int frame = 0; frame < 24; ++frame) {
        Pose head = SphereView::head();
        head.orientation = glm::angleAxis(glm::radians(0.15 * frame), glm::dvec3(0.0, 1.0, 0.0));  // 0.15°: ≈ 0.2 px
        renderer.render(head);
        const StereoImages images = renderer.read_back();
        double sum = 0.0;
        for (size_t i = 0; i < images.hdr[0].size(); i += 4) sum += images.hdr[0][i + 1];  // green
        energy.push_back(sum);
    }
    double mean = 0.0, change = 0.0;
    for (double e : energy) mean += e / energy.size();
    for (size_t i = 1; i < energy.size(); ++i) change += std::abs(energy[i] - energy[i - 1]) / (energy.size() - 1);
    *mean_energy = mean;
    return change / mean;
}

// Specular AA must cut the flicker to under half and keep the highlight's energy within
// 35 % (widening spreads it, it does not dim it away). Records and prints the figures.
void expect_specular_aa_steadies(vk::VulkanContext& ctx, bool normal_mapped) {
    double plain_energy = 0.0, filtered_energy = 0.0;
    const double plain = highlight_flicker(ctx, false, &plain_energy, normal_mapped);
    const double filtered = highlight_flicker(ctx, true, &filtered_energy, normal_mapped);
    ::testing::Test::RecordProperty("flicker_without", std::to_string(plain));
    ::testing::Test::RecordProperty("flicker_with", std::to_string(filtered));
    std::printf("%shighlight frame-to-frame change / mean energy: without specular AA %.4f, with %.4f (ratio %.3f); "
                "mean energy %.1f vs %.1f\n", normal_mapped ? "normal-mapped: " : "", plain, filtered, filtered / plain,
                plain_energy, filtered_energy);
    ASSERT_GT(plain_energy, 0.0);
    EXPECT_LT(filtered, 0.5 * plain);
    EXPECT_NEAR(filtered_energy / plain_energy, 1.0, 0.35);
}

TEST_F(AntialiasingTest, SpecularAntialiasingSteadiesAHighlightUnderASlowTurn) { expect_specular_aa_steadies(ctx(), false); }

// The same on a normal-mapped sphere: bumps finer than a pixel make many sub-pixel
// highlights, which sparkle under the turn; the normal's screen-space variance now comes
// from the fetched normals (docs/rendering.md has the figures).
TEST_F(AntialiasingTest, SpecularAntialiasingSteadiesANormalMappedSphereUnderASlowTurn) {
    expect_specular_aa_steadies(ctx(), true);
}

// With every camera effect on, the passes that draw geometry (forward, and velocity for
// motion blur) are the multisampled ones, the depth readers read the resolved depth, and
// validation stays silent in both stereo modes over a few moving frames.
TEST_F(AntialiasingTest, EveryGeometryPassIsMultisampledWithTheEffectsOn) {
    const std::vector<uint32_t> counts = supported_sample_counts(ctx());
    if (counts.back() == 1) GTEST_SKIP() << "the device has no multisampling";
    Scene scene = lit_boxes_scene();
    scene.effects.tonemap = TonemapEffect{};
    scene.effects.bloom = BloomEffect{};
    scene.effects.dof = DofEffect{};
    scene.effects.motion_blur = MotionBlurEffect{};
    scene.antialiasing = Antialiasing{};
    scene.antialiasing.post = PostFilter::Fxaa;
    for (StereoMode mode : {StereoMode::TwoPass, StereoMode::Multiview}) {
        SCOPED_TRACE(to_string(mode));
        StereoRenderer renderer(ctx(), SphereView::hmd(), scene, options_for(mode, counts.back()));
        EXPECT_EQ(renderer.multisampled_passes(), (std::vector<std::string>{"forward", "velocity"}));
        for (int frame = 0; frame < 3; ++frame) {
            Pose head = SphereView::head();
            head.orientation = glm::angleAxis(glm::radians(2.0 * frame), glm::dvec3(0.0, 1.0, 0.0));
            renderer.render(head, int64_t(frame) * 11'111'111);
        }
        const StereoImages images = renderer.read_back();
        for (float v : images.hdr[0]) ASSERT_TRUE(std::isfinite(v));
    }
}

TEST_F(AntialiasingTest, ACountTheDeviceLacksIsBadInputNamingTheSupportedOnes) {
    const Scene scene = tilted_quad_scene();
    try {
        StereoRenderer renderer(ctx(), quad_hmd(), scene, options_for(StereoMode::TwoPass, 3));
        FAIL() << "3 samples per pixel were accepted";
    } catch (const InputError& e) {
        std::string list;
        for (uint32_t n : supported_sample_counts(ctx())) list += (list.empty() ? "" : ", ") + std::to_string(n);
        EXPECT_NE(std::string(e.what()).find("--msaa 3"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("supports only " + list + " samples"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace parallax::testing
