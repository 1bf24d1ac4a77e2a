// OpenEXR cube-layout environment maps (envmap=cube, docs/formats.md) on the real device
// with validation on: the Vulkan cube made from OrientationCube.exr agrees with OpenEXR's
// own CubeMap functions, with the cube made from OrientationLatLong.exr (the same labelled
// environment), and puts the labelled axes on the right faces; a scene file with a cube
// map renders without NaN.
#include <ImfEnvmap.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "render/frame_resources.hpp"
#include "render/scene/scene_loader.hpp"
#include "tests/render/ibl_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

namespace fs = std::filesystem;
const fs::path kOrientation = kHdr / "openexr-images" / "MultiResolution";

#define REQUIRE_ORIENTATION_IMAGES()                                                     \
    if (!fs::exists(kOrientation / "OrientationCube.exr") || !fs::exists(kOrientation / "OrientationLatLong.exr")) \
    GTEST_SKIP() << "skipped: ../shared/data not found"

// The cube-layout pixel nearest direction d, found by OpenEXR's own CubeMap functions
// (the reference the shader must match, not a re-derivation of it).
glm::dvec3 openexr_cube_nearest(const HdrImage& map, const glm::dvec3& d) {
    const Imath::Box2i window({0, 0}, {int(map.width) - 1, int(map.height) - 1});
    Imf::CubeMapFace face;
    Imath::V2f in_face;
    Imf::CubeMap::faceAndPixelPosition(Imath::V3f(float(d.x), float(d.y), float(d.z)), window, face, in_face);
    const Imath::V2f p = Imf::CubeMap::pixelPosition(face, window, in_face);
    const uint32_t x = std::min(uint32_t(std::lround(p.x)), map.width - 1);
    const uint32_t y = std::min(uint32_t(std::lround(p.y)), map.height - 1);
    const float* px = &map.rgba[4 * (size_t(y) * map.width + x)];
    return {px[0], px[1], px[2]};
}

// Vulkan's cube-face selection (spec, "Cube Map Face Selection"): the face and texel a
// sampler reads for direction d, independent of the shaders.
struct FaceTexel {
    int face;
    uint32_t x, y;
};
FaceTexel vulkan_texel(const glm::dvec3& d, uint32_t size) {
    const glm::dvec3 a = glm::abs(d);
    struct Selected {
        int face;
        double sc, tc, ma;
    } f;
    if (a.x >= a.y && a.x >= a.z) f = d.x > 0 ? Selected{0, -d.z, -d.y, a.x} : Selected{1, d.z, -d.y, a.x};
    else if (a.y >= a.z) f = d.y > 0 ? Selected{2, d.x, d.z, a.y} : Selected{3, d.x, -d.z, a.y};
    else f = d.z > 0 ? Selected{4, d.x, -d.y, a.z} : Selected{5, -d.x, -d.y, a.z};
    auto index = [&](double c) { return std::min(uint32_t((c / f.ma + 1.0) * 0.5 * size), size - 1); };
    return {f.face, index(f.sc), index(f.tc)};
}

IblSettings source_only() {
    IblSettings s = uncached();
    s.prefilter_samples = 4;  // these tests read the source cube; the GGX chain only has to run
    return s;
}

const vk::Cubemap& source_cube(const FrameResources& frame) { return frame.lighting()->source(); }

class IblCubeLayoutTest : public VulkanTest {};

TEST_F(IblCubeLayoutTest, CubeMatchesOpenExrCubeMapFunctions) {
    REQUIRE_ORIENTATION_IMAGES();
    const Scene scene = map_scene(kOrientation / "OrientationCube.exr");
    ASSERT_EQ(scene.environment.map.layout, MapLayout::Cube);
    FrameResources frame(ctx(), scene, source_only());
    const vk::Cubemap& cube = source_cube(frame);
    ASSERT_EQ(cube.size(), 512u);  // the file's 512² faces, not a quarter of its width
    expect_cube_shows(read_cube_level(ctx(), cube, 0), cube.size(),
                      [&](const glm::dvec3& d) { return openexr_cube_nearest(scene.environment.map, d); });
}

// Face `level` texels of both cubes compared where the lat-long cube is locally smooth: the
// label, line and text edges are where the two files' own resampling differs most.
struct Agreement {
    double mean_abs = 0.0, worst = 0.0;
    size_t compared = 0, total = 0;
};
Agreement compare_smooth_texels(const std::vector<float>& a, const std::vector<float>& b, uint32_t n) {
    Agreement r;
    auto luma = [&](int f, uint32_t x, uint32_t y) {
        const glm::dvec3 t = texel(b, n, f, x, y);
        return t.r + t.g + t.b;
    };
    for (int f = 0; f < 6; ++f)
        for (uint32_t y = 1; y + 1 < n; ++y)
            for (uint32_t x = 1; x + 1 < n; ++x) {
                ++r.total;
                double lo = 1e30, hi = -1e30;
                for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i) lo = std::min(lo, luma(f, x + i, y + j)), hi = std::max(hi, luma(f, x + i, y + j));
                if (hi - lo > 0.15 * hi) continue;  // an edge within a texel
                const glm::dvec3 e = glm::abs(texel(a, n, f, x, y) - texel(b, n, f, x, y));
                const double err = std::max({e.r, e.g, e.b});
                r.mean_abs += err;
                r.worst = std::max(r.worst, err);
                ++r.compared;
            }
    if (r.compared) r.mean_abs /= double(r.compared);
    return r;
}

// The same cube with every face mirrored left to right: what a flipped face would give.
std::vector<float> mirrored(const std::vector<float>& cube, uint32_t n) {
    std::vector<float> out(cube.size());
    for (size_t row = 0; row < 6 * size_t(n); ++row)
        for (uint32_t x = 0; x < n; ++x)
            for (int c = 0; c < 4; ++c) out[4 * (row * n + x) + c] = cube[4 * (row * n + (n - 1 - x)) + c];
    return out;
}

TEST_F(IblCubeLayoutTest, CubeAndLatLongFilesOfTheSameEnvironmentGiveTheSameCube) {
    REQUIRE_ORIENTATION_IMAGES();
    FrameResources cube_frame(ctx(), map_scene(kOrientation / "OrientationCube.exr"), source_only());
    FrameResources latlong_frame(ctx(), map_scene(kOrientation / "OrientationLatLong.exr"), source_only());
    const vk::Cubemap& from_cube = source_cube(cube_frame);
    const vk::Cubemap& from_latlong = source_cube(latlong_frame);
    // Compared at 64² faces: level 3 of the 512² cube, level 2 of the 256² one.
    const uint32_t n = 64;
    const uint32_t cube_level = std::bit_width(from_cube.size() / n) - 1;
    const uint32_t latlong_level = std::bit_width(from_latlong.size() / n) - 1;
    ASSERT_EQ(from_cube.size(cube_level), n);
    ASSERT_EQ(from_latlong.size(latlong_level), n);
    const std::vector<float> a = read_cube_level(ctx(), from_cube, cube_level);
    const std::vector<float> b = read_cube_level(ctx(), from_latlong, latlong_level);
    const Agreement same = compare_smooth_texels(a, b, n);
    std::printf("cube vs lat-long at %u²: %zu of %zu texels smooth, mean |Δ| %.4f, worst %.4f\n", n, same.compared,
                same.total, same.mean_abs, same.worst);
    // Measured on lavapipe: 13190 of 23064 texels smooth, mean 0.0039, worst 0.087; with
    // the faces mirrored mean 0.021, worst 0.64 (background ≈ 1, lines and labels ≈ 0).
    EXPECT_GT(same.compared, same.total / 2);
    EXPECT_LT(same.mean_abs, 0.01);
    EXPECT_LT(same.worst, 0.15);
    const Agreement flipped = compare_smooth_texels(mirrored(a, n), b, n);
    std::printf("the same with the cube-layout faces mirrored: mean |Δ| %.4f, worst %.4f\n", flipped.mean_abs,
                flipped.worst);
    EXPECT_GT(flipped.mean_abs, 3.0 * same.mean_abs);
    EXPECT_GT(flipped.worst, 3.0 * same.worst);
}

// The image's labels (docs/formats.md): on each face, two black lines run from the centre
// toward the two positive axes of the face's plane (+X face: toward +Y and +Z; −Y face:
// toward +X and +Z), with nothing black the opposite way. Each must appear on the Vulkan
// face and texel the sampler reads for that direction. Checked at 0.25 and 0.3 of the
// half-face from the centre: the face labels (+X, …) lie within 0.2 of it, and the lines
// end at 0.4, where the axis letters are.
double darkest_near(const std::vector<float>& cube, uint32_t n, const FaceTexel& t) {
    double darkest = 1e30;
    for (int j = -1; j <= 1; ++j)
        for (int i = -1; i <= 1; ++i) {
            const uint32_t x = std::clamp(int(t.x) + i, 0, int(n) - 1), y = std::clamp(int(t.y) + j, 0, int(n) - 1);
            const glm::dvec3 v = texel(cube, n, t.face, x, y);
            darkest = std::min(darkest, std::max({v.r, v.g, v.b}));  // black, not blue text
        }
    return darkest;
}

TEST_F(IblCubeLayoutTest, LabelledAxesLandOnTheirVulkanFaces) {
    REQUIRE_ORIENTATION_IMAGES();
    FrameResources frame(ctx(), map_scene(kOrientation / "OrientationCube.exr"), source_only());
    const vk::Cubemap& cube = source_cube(frame);
    const std::vector<float> texels = read_cube_level(ctx(), cube, 0);
    const uint32_t n = cube.size();
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (int face = 0; face < 6; ++face) {
        const glm::dvec3 normal = axes[face / 2] * (face % 2 ? -1.0 : 1.0);
        for (int other = 0; other < 3; ++other) {
            if (other == face / 2) continue;
            for (double t : {0.25, 0.3}) {
                const FaceTexel along = vulkan_texel(normal + t * axes[other], n);
                const FaceTexel against = vulkan_texel(normal - t * axes[other], n);
                ASSERT_EQ(along.face, face);
                // Measured: the lines 0.06–0.19, the other way 0.76–0.99 (background ≈ 1).
                EXPECT_LT(darkest_near(texels, n, along), 0.25) << "face " << face << " toward +axis " << other << " at " << t;
                EXPECT_GT(darkest_near(texels, n, against), 0.5) << "face " << face << " toward -axis " << other << " at " << t;
            }
        }
    }
}

// A scene file naming a cube map loads it as a cube and renders it, background and IBL
// lighting of a sphere, with every HDR value finite.
TEST_F(IblCubeLayoutTest, SceneFileWithACubeMapRendersWithoutNan) {
    REQUIRE_ORIENTATION_IMAGES();
    const fs::path dir = fs::temp_directory_path() / ("parallax_cube_scene_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    fs::copy_file(kOrientation / "OrientationCube.exr", dir / "cube.exr", fs::copy_options::overwrite_existing);
    std::ofstream(dir / "scene.json") << R"({"environment": {"map": "cube.exr", "intensity": 1.5}})";
    Scene scene = load_scene(dir / "scene.json");
    fs::remove_all(dir);
    ASSERT_EQ(scene.environment.map.layout, MapLayout::Cube);
    Material rough;
    rough.roughness_factor = 0.6f;
    add_sphere(scene, glm::vec3(0.0f), 1.0f, rough);
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    options.distortion = false;
    Pose head;
    head.position = glm::dvec3(0.0, 0.0, 3.0);
    const EyeFov fov{-0.6f, 0.6f, 0.6f, -0.6f};
    const StereoImages images = render_once(ctx(), small_hmd(48, 48, fov, fov, 0.0f), scene, head, options);
    for (const auto& eye : images.hdr) {
        ASSERT_FALSE(eye.empty());
        for (float v : eye) ASSERT_TRUE(std::isfinite(v));
    }
    const float* centre = &images.hdr[0][4 * (24 * 48 + 24)];  // the sphere, lit by the map
    EXPECT_GT(centre[0] + centre[1] + centre[2], 0.1f);
    const float* corner = &images.hdr[0][4 * (2 * 48 + 2)];  // the background: the map itself
    EXPECT_GT(corner[0] + corner[1] + corner[2], 0.1f);
}

// The background (forward_sky.frag, the map sampled along each pixel's ray; its layout a
// specialisation constant of the sky pipeline) shows the same labelled environment from
// the cube file as from the lat-long one: a cube read as lat-long, or the reverse, puts
// other texels there. The view spans three faces (yawed 30°, pitched 35° up).
TEST_F(IblCubeLayoutTest, BackgroundOfTheCubeFileMatchesTheLatLongFileOfTheSameEnvironment) {
    REQUIRE_ORIENTATION_IMAGES();
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    options.distortion = false;
    Pose head;
    head.orientation = glm::angleAxis(0.5236, glm::dvec3(0, 1, 0)) * glm::angleAxis(0.6109, glm::dvec3(1, 0, 0));
    const EyeFov fov{-1.0f, 1.0f, 1.0f, -1.0f};
    const HmdProfile hmd = small_hmd(96, 96, fov, fov, 0.0f);
    const StereoImages cube = render_once(ctx(), hmd, map_scene(kOrientation / "OrientationCube.exr"), head, options);
    const StereoImages latlong =
        render_once(ctx(), hmd, map_scene(kOrientation / "OrientationLatLong.exr"), head, options);
    for (int e = 0; e < 2; ++e) {
        ASSERT_EQ(cube.hdr[e].size(), latlong.hdr[e].size());
        double sum = 0.0;
        size_t far_off = 0;
        for (size_t i = 0; i < cube.hdr[e].size(); i += 4)
            for (int c = 0; c < 3; ++c) {
                const double d = std::abs(double(cube.hdr[e][i + c]) - double(latlong.hdr[e][i + c]));
                sum += d;
                far_off += d > 0.5;
            }
        const double mean = sum / double(3 * cube.hdr[e].size() / 4);
        std::printf("eye %d: background cube vs lat-long mean |Δ| %.4f, %zu channels off by > 0.5\n", e, mean, far_off);
        // Measured on lavapipe: mean 0.0216, 9 of 27,648 channels (the labels' edges at
        // the two files' own resolutions); with the cube read as lat-long (the layout
        // constant forced to 0) mean 0.0856, 1,585 channels.
        EXPECT_LT(mean, 0.05) << "eye " << e;
        EXPECT_LT(far_off, cube.hdr[e].size() / 4 / 20) << "eye " << e;
    }
}

}  // namespace
}  // namespace parallax::testing
