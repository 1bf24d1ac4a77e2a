// The lens mesh (render/lens_mesh.*, render/passes/lens_mesh_pass.*, shaders/lens_mesh.*)
// against the per-pixel formula: its density rule on the CPU, and real renders on lavapipe
// (validation on) — the panel image beside the per-pixel pass's, rendered features at the
// panel positions the k1/k2/chroma formula predicts per channel, and timewarp moving them
// by the predicted number of panel pixels. The formula is written out here again, so a
// wrong k1, k2 or chroma in the renderer cannot agree with itself.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>

#include "render/lens_mesh.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

using testing::VulkanTest;

HmdProfile test_headset() { return testing::vive_at_two_fifths(); }

RendererOptions options_for(DistortionPath path) {
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;  // what --stereo auto picks on lavapipe
    options.distortion_path = path;
    return options;
}

const char* name_of(DistortionPath path) { return to_string(path); }

// ---- The formula, independently of the renderer ----

struct Tangents {
    double left, right, up, down;
    explicit Tangents(const EyeFov& f)
        : left(std::tan(double(f.angle_left))), right(std::tan(double(f.angle_right))),
          up(std::tan(double(f.angle_up))), down(std::tan(double(f.angle_down))) {}
};

// Channel c of the panel point at tangent t samples the eye image at t·(1 + k1 r² + k2 r⁴)·chroma[c].
glm::dvec2 formula(const LensDistortion& lens, glm::dvec2 t, int c) {
    const double r2 = t.x * t.x + t.y * t.y;
    return t * ((1.0 + double(lens.k1) * r2 + double(lens.k2) * r2 * r2) * double(lens.chroma[c]));
}

glm::dvec2 panel_tangent(const Tangents& tan, uint32_t w, uint32_t h, uint32_t col, uint32_t row) {
    return {tan.left + (tan.right - tan.left) * (col + 0.5) / w, tan.up + (tan.down - tan.up) * (row + 0.5) / h};
}

// ---- Point features: small emissive squares at known directions ----

// A square facing the eye 3 m away whose image spans `centre` ± kHalf in tangent space.
constexpr double kHalf = 0.025;

struct Features {
    std::vector<glm::dvec2> centres;  // tangent positions, seen from the head at the origin
    Scene scene;
};

Features feature_grid() {
    Features f;
    for (double y : {-0.45, -0.15, 0.15, 0.45})
        for (double x : {-0.6, -0.3, 0.0, 0.3, 0.6}) f.centres.push_back({x, y});
    for (const glm::dvec2& c : f.centres)
        testing::add_emissive_square(f.scene, glm::vec3(3.0 * c.x, 3.0 * c.y, -3.0), float(6.0 * kHalf),
                                     glm::vec3(4.0f));
    return f;
}

// The eye image as the rasterizer makes it: a render pixel is lit iff its centre is inside
// the square (edges nowhere near a centre for these positions); the bilinear fetch of it at
// continuous pixel coordinates (sx, sy).
double sampled_square(const Tangents& tan, uint32_t w, uint32_t h, glm::dvec2 centre, double sx, double sy) {
    auto lit = [&](int i, int j) {
        if (i < 0 || j < 0 || i >= int(w) || j >= int(h)) return 0.0;
        const double x = tan.left + (tan.right - tan.left) * (i + 0.5) / w;
        const double y = tan.up + (tan.down - tan.up) * (j + 0.5) / h;
        return std::abs(x - centre.x) <= kHalf && std::abs(y - centre.y) <= kHalf ? 1.0 : 0.0;
    };
    const double px = sx - 0.5, py = sy - 0.5;
    const int i = int(std::floor(px)), j = int(std::floor(py));
    const double fx = px - i, fy = py - j;
    return (1 - fx) * (1 - fy) * lit(i, j) + fx * (1 - fy) * lit(i + 1, j) + (1 - fx) * fy * lit(i, j + 1) +
           fx * fy * lit(i + 1, j + 1);
}

struct Spot {
    double col = 0.0, row = 0.0, weight = 0.0;
    int col0 = 0, col1 = -1, row0 = 0, row1 = -1;  // the window the measurement uses
};

// Where channel c of the panel shows the square at `centre`: the intensity-weighted centroid
// of the formula's panel image of it, with the display pose rotated by `warp` (display eye
// -> render eye, as FrameResources::set_timewarp writes it).
Spot predicted_spot(const HmdProfile& hmd, int eye, int c, glm::dvec2 centre, const glm::dmat3& warp) {
    const Tangents tan(hmd.fov[eye]);
    const uint32_t w = hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    Spot s;
    s.col0 = int(w);
    s.row0 = int(h);
    for (uint32_t row = 0; row < h; ++row)
        for (uint32_t col = 0; col < w; ++col) {
            const glm::dvec3 d = warp * glm::dvec3(formula(hmd.distortion, panel_tangent(tan, w, h, col, row), c), -1.0);
            if (d.z >= 0.0) continue;
            const glm::dvec2 q = glm::dvec2(d) / -d.z;
            const double v = sampled_square(tan, w, h, centre, (q.x - tan.left) / (tan.right - tan.left) * w,
                                            (tan.up - q.y) / (tan.up - tan.down) * h);
            if (v <= 0.0) continue;
            s.col += v * (col + 0.5);
            s.row += v * (row + 0.5);
            s.weight += v;
            s.col0 = std::min(s.col0, int(col));
            s.col1 = std::max(s.col1, int(col));
            s.row0 = std::min(s.row0, int(row));
            s.row1 = std::max(s.row1, int(row));
        }
    if (s.weight > 0.0) {
        s.col /= s.weight;
        s.row /= s.weight;
    }
    return s;
}

// The centroid of channel c of the rendered panel in a window (`around`'s, grown by `margin`).
Spot measured_spot(const StereoImages& images, int eye, int c, const Spot& around, int margin) {
    Spot s;
    const int w = int(images.panel_width), h = int(images.panel_height);
    for (int row = std::max(0, around.row0 - margin); row <= std::min(h - 1, around.row1 + margin); ++row)
        for (int col = std::max(0, around.col0 - margin); col <= std::min(w - 1, around.col1 + margin); ++col) {
            const double v = images.panel[eye][4 * (size_t(row) * w + col) + c] / 255.0;
            s.col += v * (col + 0.5);
            s.row += v * (row + 0.5);
            s.weight += v;
        }
    if (s.weight > 0.0) {
        s.col /= s.weight;
        s.row /= s.weight;
    }
    return s;
}

Pose origin() { return Pose{}; }

// ---- The density rule (CPU) ----

TEST(LensMeshDensity, DefaultIsTheSmallestOnTheLadderWithinTheLimitOnEveryBuiltIn) {
    const std::vector<uint32_t> ladder = lens_mesh_density_ladder();
    const auto at = std::find(ladder.begin(), ladder.end(), kDefaultLensMeshCells);
    ASSERT_NE(at, ladder.end()) << "the default density is not on the measured ladder";
    ASSERT_NE(at, ladder.begin());
    double worst_below = 0.0;  // the next coarser density, worst over the headsets
    for (const std::string& name : builtin_hmd_names()) {
        const HmdProfile hmd = resolve_hmd(name);
        const LensMeshError e = measure_lens_mesh_error(hmd, build_lens_mesh(hmd, kDefaultLensMeshCells));
        std::printf("%s: %u cells, %llu triangles, max %.4f %.4f %.4f px, p99 %.4f %.4f %.4f px\n", name.c_str(),
                    e.cells, static_cast<unsigned long long>(e.triangles), e.max_px[0], e.max_px[1], e.max_px[2],
                    e.p99_px[0], e.p99_px[1], e.p99_px[2]);
        for (int c = 0; c < 3; ++c) {
            EXPECT_LE(e.max_px[c], kLensMeshMaxErrorPx) << name << " channel " << c;
            EXPECT_LE(e.p99_px[c], e.max_px[c]);
            EXPECT_GT(e.p99_px[c], 0.0) << name << ": the mesh cannot be exact for a curved lens";
        }
        EXPECT_GT(e.lit_pixels, e.panel_pixels / 4) << name;
        EXPECT_LT(e.lit_pixels, e.panel_pixels) << name << ": the lens hides the image's corners";
        EXPECT_EQ(e.uncovered_lit_pixels, 0u) << name << ": a lit panel pixel no triangle covers";
        worst_below = std::max(worst_below, measure_lens_mesh_error(hmd, build_lens_mesh(hmd, *(at - 1))).worst_px());
    }
    EXPECT_GT(worst_below, kLensMeshMaxErrorPx) << "a coarser mesh would do: " << *(at - 1) << " cells";
}

// The smallest rung of the ladder whose measured error holds, by measuring every rung.
uint32_t smallest_density_within_the_limit(const HmdProfile& hmd) {
    for (uint32_t cells : lens_mesh_density_ladder())
        if (measure_lens_mesh_error(hmd, build_lens_mesh(hmd, cells)).worst_px() <= kLensMeshMaxErrorPx) return cells;
    return lens_mesh_density_ladder().back();
}

// A renderer's density is its headset's: lens_mesh_cells_for measures two or three rungs,
// and picks what measuring all of them would. The built-ins need the default (the test
// above measures every one at the default and the rung below); the peer comparison's
// coarser 640×720 panel (replays/hmds/) fewer cells; that lens on a panel 2.5 times as
// fine more.
TEST(LensMeshDensity, EachHeadsetGetsTheSmallestDensityWithinTheLimit) {
    for (const std::string& name : builtin_hmd_names())
        EXPECT_EQ(lens_mesh_cells_for(resolve_hmd(name)), kDefaultLensMeshCells) << name;
    const HmdProfile sample =
        load_hmd_profile(std::string(PARALLAX_SOURCE_DIR) + "/replays/hmds/sample_640x720_90.json");
    HmdProfile fine = sample;
    fine.name = "sample-640x720-90 at 1600x1800";
    fine.eye_resolution = {1600, 1800};
    const auto chosen = [](const HmdProfile& hmd) {
        const uint32_t cells = lens_mesh_cells_for(hmd);
        EXPECT_EQ(cells, smallest_density_within_the_limit(hmd)) << hmd.name;
        EXPECT_LE(measure_lens_mesh_error(hmd, build_lens_mesh(hmd, cells)).worst_px(), kLensMeshMaxErrorPx)
            << hmd.name;
        return cells;
    };
    EXPECT_LT(chosen(sample), kDefaultLensMeshCells);
    EXPECT_GT(chosen(fine), kDefaultLensMeshCells);
}

TEST(LensMeshDensity, ErrorFallsWithDensityAndVanishesWithoutDistortion) {
    HmdProfile hmd = resolve_hmd("vive-90");
    double previous = std::numeric_limits<double>::infinity();
    for (uint32_t cells : {8u, 16u, 32u, 64u}) {
        const LensMeshError e = measure_lens_mesh_error(hmd, build_lens_mesh(hmd, cells));
        EXPECT_LT(e.worst_px(), previous / 3.0) << cells << " cells: linear interpolation's error is O(h²)";
        previous = e.worst_px();
    }
    EXPECT_GT(measure_lens_mesh_error(hmd, build_lens_mesh(hmd, 8)).worst_px(), 1.0);
    hmd.distortion = LensDistortion{};  // the identity lens: interpolation is exact, every pixel lit
    const LensMeshError flat = measure_lens_mesh_error(hmd, build_lens_mesh(hmd, 4));
    EXPECT_LT(flat.worst_px(), 1e-3);
    EXPECT_EQ(flat.lit_pixels, flat.panel_pixels);
    EXPECT_THROW(build_lens_mesh(hmd, 0), std::invalid_argument);
}

// ---- Rendered ----

class LensMeshRender : public VulkanTest {};

// A renderer builds the default density, the one it is told, or for 0 its headset's
// measured one; without a lens mesh it has none.
TEST_F(LensMeshRender, BuildsTheDensityItIsToldOrItsHeadsetsFor0) {
    const HmdProfile hmd = test_headset();
    const Scene scene = testing::lit_boxes_scene();
    EXPECT_EQ(StereoRenderer(ctx(), hmd, scene, options_for(DistortionPath::Mesh)).lens_mesh_cells(),
              kDefaultLensMeshCells);
    RendererOptions measured_options = options_for(DistortionPath::Mesh);
    measured_options.lens_mesh_cells = 0;
    const StereoRenderer measured(ctx(), hmd, scene, measured_options);
    EXPECT_EQ(measured.lens_mesh_cells(), lens_mesh_cells_for(hmd));
    EXPECT_LT(measured.lens_mesh_cells(), kDefaultLensMeshCells) << "2/5 of vive-90's panel needs fewer cells";
    RendererOptions told = options_for(DistortionPath::Mesh);
    told.lens_mesh_cells = 12;
    EXPECT_EQ(StereoRenderer(ctx(), hmd, scene, told).lens_mesh_cells(), 12u);
    EXPECT_EQ(StereoRenderer(ctx(), hmd, scene, options_for(DistortionPath::PerPixel)).lens_mesh_cells(), 0u);
}

// The mesh and the per-pixel pass give the same panel except where the lens edge crosses
// a pixel; pixels outside the lens are exactly black in both.
TEST_F(LensMeshRender, MatchesThePerPixelPassAndLeavesOutsideTheLensBlack) {
    const HmdProfile hmd = test_headset();
    const Scene scene = testing::lit_boxes_scene();
    const StereoImages mesh = testing::render_once(ctx(), hmd, scene, origin(), options_for(DistortionPath::Mesh));
    const StereoImages per_pixel =
        testing::render_once(ctx(), hmd, scene, origin(), options_for(DistortionPath::PerPixel));
    const uint32_t w = hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    ASSERT_EQ(mesh.panel_width, w);
    ASSERT_EQ(per_pixel.panel_width, w);
    for (int eye = 0; eye < 2; ++eye) {
        const Tangents tan(hmd.fov[eye]);
        // Half a render pixel of the image's border, in tangent units: a channel whose source
        // lies this close to it may fall either side of it in the two paths (lens-edge pixel).
        const double band_x = 1.5 * (tan.right - tan.left) / w, band_y = 1.5 * (tan.up - tan.down) / h;
        size_t edge = 0, outside = 0, lit = 0, edge_differing = 0, lit_differing = 0;
        std::array<int, 3> worst_interior{};
        for (uint32_t row = 0; row < h; ++row)
            for (uint32_t col = 0; col < w; ++col) {
                const glm::dvec2 t = panel_tangent(tan, w, h, col, row);
                bool near_edge = false, any_inside = false;
                for (int c = 0; c < 3; ++c) {
                    const glm::dvec2 s = formula(hmd.distortion, t, c);
                    const bool inside = s.x >= tan.left && s.x <= tan.right && s.y >= tan.down && s.y <= tan.up;
                    const bool inside_grown = s.x >= tan.left - band_x && s.x <= tan.right + band_x &&
                                              s.y >= tan.down - band_y && s.y <= tan.up + band_y;
                    const bool inside_shrunk = s.x >= tan.left + band_x && s.x <= tan.right - band_x &&
                                               s.y >= tan.down + band_y && s.y <= tan.up - band_y;
                    any_inside |= inside;
                    near_edge |= inside_grown && !inside_shrunk;
                }
                const size_t i = 4 * (size_t(row) * w + col);
                if (near_edge) {
                    ++edge;
                    for (int c = 0; c < 3; ++c)
                        if (std::abs(int(mesh.panel[eye][i + c]) - int(per_pixel.panel[eye][i + c])) > 2) {
                            ++edge_differing;
                            break;
                        }
                    continue;
                }
                if (!any_inside) {
                    ++outside;
                    for (int c = 0; c < 3; ++c) {
                        ASSERT_EQ(mesh.panel[eye][i + c], 0) << "eye " << eye << " (" << col << ", " << row << ")";
                        ASSERT_EQ(per_pixel.panel[eye][i + c], 0) << "eye " << eye << " (" << col << ", " << row << ")";
                    }
                    continue;
                }
                ++lit;
                bool differs = false;
                for (int c = 0; c < 3; ++c) {
                    const int d = std::abs(int(mesh.panel[eye][i + c]) - int(per_pixel.panel[eye][i + c]));
                    worst_interior[c] = std::max(worst_interior[c], d);
                    differs |= d > 2;
                }
                lit_differing += differs;
            }
        std::printf("eye %d: %zu lit, %zu outside, %zu lens-edge (%zu of them differ by more than 2/255); "
                    "%zu lit pixels differ by more than 2/255, worst R %d G %d B %d /255\n",
                    eye, lit, outside, edge, edge_differing, lit_differing, worst_interior[0], worst_interior[1],
                    worst_interior[2]);
        // Away from the lens edge the two agree within 2/255, except on the scene's own hard
        // edges, where the mesh's geometric error (≤ 0.04 px at this panel, see the density
        // test) times a full-contrast step of 255 per pixel is a few levels: those stay rare
        // and small.
        EXPECT_LE(lit_differing, lit / 2000) << "eye " << eye;
        for (int c = 0; c < 3; ++c) EXPECT_LE(worst_interior[c], 4) << "eye " << eye << " channel " << c;
        // The lens edge is a closed curve about as long as the panel's perimeter, a few pixels wide.
        EXPECT_GT(edge, 0u);
        EXPECT_LT(edge, size_t(4) * 2 * (w + h)) << "eye " << eye;
        EXPECT_GT(outside, size_t(w) * h / 5) << "eye " << eye << ": the lens hides the corners";
        EXPECT_GT(lit, size_t(w) * h / 4) << "eye " << eye;
    }
    testing::save_panels(mesh, "lens_mesh_boxes");
    testing::save_panels(per_pixel, "lens_mesh_boxes_per_pixel");
}

// Features at known directions land where the formula puts them, per channel, in both eyes
// and through both paths: a wrong k1, k2 or chroma (or a channel mixed up) moves them by pixels.
TEST_F(LensMeshRender, FeaturesLandWhereTheLensFormulaPutsThemPerChannel) {
    const HmdProfile hmd = test_headset();
    const Features features = feature_grid();
    for (DistortionPath path : {DistortionPath::Mesh, DistortionPath::PerPixel}) {
        const StereoImages images = testing::render_once(ctx(), hmd, features.scene, origin(), options_for(path));
        double worst = 0.0, chroma_spread = 0.0;
        for (int eye = 0; eye < 2; ++eye)
            for (const glm::dvec2& centre : features.centres) {
                std::array<Spot, 3> predicted;
                for (int c = 0; c < 3; ++c) {
                    predicted[c] = predicted_spot(hmd, eye, c, centre, glm::dmat3(1.0));
                    ASSERT_GT(predicted[c].weight, 4.0) << "feature at " << centre.x << ", " << centre.y;
                    const Spot measured = measured_spot(images, eye, c, predicted[c], 3);
                    const double error = std::hypot(measured.col - predicted[c].col, measured.row - predicted[c].row);
                    worst = std::max(worst, error);
                    EXPECT_LE(error, 0.1) << name_of(path) << " eye " << eye << " channel " << c << " feature ("
                                          << centre.x << ", " << centre.y << "): measured (" << measured.col << ", "
                                          << measured.row << "), formula (" << predicted[c].col << ", "
                                          << predicted[c].row << ")";
                }
                chroma_spread = std::max(chroma_spread, std::hypot(predicted[2].col - predicted[0].col,
                                                                   predicted[2].row - predicted[0].row));
            }
        std::printf("%s: worst feature offset from the formula %.3f px; chromatic spread R-B up to %.2f px\n",
                    name_of(path), worst, chroma_spread);
        // The check can see chroma: red and blue sit pixels apart at the outer features.
        EXPECT_GT(chroma_spread, 1.0);
    }
}

// Timewarp in the image: the scene rendered once, composited for the render pose and for
// the display pose turned 2° to the left; every feature moves right by the number of panel
// pixels the formula predicts for that rotation.
TEST_F(LensMeshRender, TimewarpMovesFeaturesByThePredictedPanelPixels) {
    const HmdProfile hmd = test_headset();
    const Features features = feature_grid();
    const double yaw = glm::radians(2.0);
    Pose turned = origin();
    turned.orientation = glm::angleAxis(yaw, glm::dvec3(0, 1, 0));
    // Display eye -> render eye (FrameResources::set_timewarp): the rendered pose is the origin's.
    const glm::dmat3 warp = glm::mat3_cast(glm::inverse(origin().orientation) * turned.orientation);
    for (DistortionPath path : {DistortionPath::Mesh, DistortionPath::PerPixel}) {
        StereoRenderer renderer(ctx(), hmd, features.scene, options_for(path));
        renderer.render_scene(origin());
        renderer.composite(origin());
        const StereoImages still = renderer.read_back();
        renderer.composite(turned);
        const StereoImages warped = renderer.read_back();
        double smallest_move = 1e9, worst = 0.0;
        for (int eye = 0; eye < 2; ++eye)
            for (const glm::dvec2& centre : features.centres) {
                const int c = 1;  // green: chroma 1
                const Spot before = predicted_spot(hmd, eye, c, centre, glm::dmat3(1.0));
                const Spot after = predicted_spot(hmd, eye, c, centre, warp);
                ASSERT_GT(after.weight, 4.0);
                const Spot seen_before = measured_spot(still, eye, c, before, 3);
                const Spot seen_after = measured_spot(warped, eye, c, after, 3);
                const double predicted_move = after.col - before.col, seen_move = seen_after.col - seen_before.col;
                smallest_move = std::min(smallest_move, seen_move);
                const double error = std::hypot(seen_move - predicted_move,
                                                (seen_after.row - seen_before.row) - (after.row - before.row));
                worst = std::max(worst, error);
                EXPECT_LE(error, 0.1) << name_of(path) << " eye " << eye << " feature (" << centre.x << ", "
                                      << centre.y << "): moved " << seen_move << " px, predicted " << predicted_move;
            }
        std::printf("%s: 2 deg yaw moves features right by at least %.2f px; worst offset from the prediction %.3f px\n",
                    name_of(path), smallest_move, worst);
        // Turning the head left moves the world right in view, by pixels (not a rounding).
        EXPECT_GT(smallest_move, 5.0);
    }
}

}  // namespace
}  // namespace parallax
