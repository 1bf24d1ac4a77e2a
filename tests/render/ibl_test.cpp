// Image-based lighting (docs/rendering.md, "Image-based lighting"), on the real device with
// validation on: the white furnace, one bright pixel lighting a Lambertian plane, the GPU
// irradiance against a brute-force CPU convolution, the cube's orientation against the
// OpenEXR lat-long convention, and the disk cache.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <tuple>

#include <glm/gtc/quaternion.hpp>

#include "render/frame_resources.hpp"
#include "render/ibl/ibl_cache.hpp"
#include "shaders/ibl_brdf_lut.comp.spv.h"
#include "shaders/ibl_downsample.comp.spv.h"
#include "shaders/ibl_equirect_to_cube.comp.spv.h"
#include "shaders/ibl_irradiance.comp.spv.h"
#include "shaders/ibl_prefilter.comp.spv.h"
#include "tests/render/ibl_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

namespace fs = std::filesystem;

// Nearest lat-long pixel in direction d.
glm::dvec3 latlong_nearest(const HdrImage& map, const glm::dvec3& d) {
    const double u = 0.5 - std::atan2(d.x, d.z) / (2.0 * M_PI);
    const double v = 0.5 - std::asin(std::clamp(d.y, -1.0, 1.0)) / M_PI;
    const uint32_t x = std::min(uint32_t(u * map.width), map.width - 1);
    const uint32_t y = std::min(uint32_t(v * map.height), map.height - 1);
    const float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
    return {p[0], p[1], p[2]};
}

// Brute force over every pixel: E(n)/π, what the irradiance cube stores.
glm::dvec3 cpu_irradiance_over_pi(const HdrImage& map, const glm::dvec3& n) {
    glm::dvec3 sum(0.0);
    for (uint32_t y = 0; y < map.height; ++y) {
        const double omega = pixel_solid_angle(map, y);
        for (uint32_t x = 0; x < map.width; ++x) {
            const double c = glm::dot(n, latlong_direction(map, x, y));
            if (c <= 0.0) continue;
            const float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
            sum += glm::dvec3(p[0], p[1], p[2]) * (omega * c);
        }
    }
    return sum / M_PI;
}

// The cache folder: inside the fresh, empty folder VulkanTest makes for each test.
class IblTest : public VulkanTest {
protected:
    fs::path cache() const { return cache_root() / "ibl"; }
};

TEST_F(IblTest, WhiteFurnaceIsOneAtEveryRoughness) {
    for (float metallic : {0.0f, 1.0f}) {
        for (float roughness : {0.05f, 0.25f, 0.5f, 0.75f, 1.0f}) {
            Material white;
            white.metallic_factor = metallic;
            white.roughness_factor = roughness;
            const double worst = worst_inside_disc(render_sphere(ctx(), furnace(white)), 1.0);
            EXPECT_LT(worst, 0.02) << "metallic " << metallic << ", roughness " << roughness;
        }
    }
}

TEST_F(IblTest, FurnaceSphereIsReallyThere) {
    // The control for the test above: a grey sphere in the same furnace is not 1, so the
    // disc checked is the sphere, not the (also 1) background.
    Material grey;
    grey.base_color_factor = glm::vec4(0.5f, 0.5f, 0.5f, 1.0f);
    grey.metallic_factor = 0.0f;
    const StereoImages images = render_sphere(ctx(), furnace(grey));
    const float* centre = &images.hdr[0][4 * ((SphereView::kSize / 2) * SphereView::kSize + SphereView::kSize / 2)];
    EXPECT_LT(centre[0], 0.7f);
    EXPECT_GT(centre[0], 0.45f);
}

TEST_F(IblTest, OneBrightPixelLightsAFacingLambertianPlane) {
    const fs::path file = kHdr / "threejs" / "spot1Lux.hdr";
    if (!fs::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found";
    Scene scene = map_scene(file);
    const HdrImage& map = scene.environment.map;
    // The light: the brightest pixel; its direction, and the map's total Σ L·Ω.
    size_t brightest = 0;
    double integrated = 0.0;
    for (uint32_t y = 0; y < map.height; ++y)
        for (uint32_t x = 0; x < map.width; ++x) {
            const size_t i = size_t(y) * map.width + x;
            integrated += map.rgba[4 * i] * pixel_solid_angle(map, y);
            if (map.rgba[4 * i] > map.rgba[4 * brightest]) brightest = i;
        }
    EXPECT_NEAR(integrated, 0.96, 0.05);
    const glm::dvec3 d = latlong_direction(map, double(brightest % map.width), double(brightest / map.width));

    // A white, fully rough dielectric plane at the origin facing d, seen head-on from 1.5 d:
    // a white Lambertian reflects E/π with E ≈ Σ L·Ω (the light is at normal incidence).
    const glm::dvec3 up = std::abs(d.y) < 0.9 ? glm::dvec3(0, 1, 0) : glm::dvec3(1, 0, 0);
    const glm::dvec3 x_axis = glm::normalize(glm::cross(up, d));
    const glm::dmat3 basis(x_axis, glm::cross(d, x_axis), d);  // +Z → d
    Material white;
    white.metallic_factor = 0.0f;
    white.roughness_factor = 1.0f;
    add_box(scene, glm::vec3(0.0f), glm::vec3(2.0f, 2.0f, 0.02f), white);
    scene.instances.back().world = glm::mat4(glm::mat3(basis));
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    options.distortion = false;
    Pose head;
    head.position = 1.5 * d;
    head.orientation = glm::quat_cast(basis);  // the eye's −Z looks along −d
    const EyeFov fov{-0.3f, 0.3f, 0.3f, -0.3f};
    const StereoImages images = render_once(ctx(), small_hmd(32, 32, fov, fov, 0.0f), scene, head, options);
    const double expected = integrated / M_PI;
    for (uint32_t y = 12; y < 20; ++y)
        for (uint32_t x = 12; x < 20; ++x) {
            const float* p = &images.hdr[0][4 * (y * 32 + x)];
            for (int ch = 0; ch < 3; ++ch) EXPECT_NEAR(p[ch], expected, 0.03 * expected) << x << "," << y;
        }

    // The irradiance cube itself, in the light's direction, to 2%.
    FrameResources frame(ctx(), scene, uncached());
    const vk::Cubemap& irradiance = frame.lighting()->irradiance();
    const std::vector<float> cube = read_cube_level(ctx(), irradiance, 0);
    int best_face = 0;
    for (int f = 1; f < 6; ++f)
        if (glm::dot(cube_direction(f, 0.5, 0.5), d) > glm::dot(cube_direction(best_face, 0.5, 0.5), d)) best_face = f;
    double best = -1.0;
    glm::dvec3 value(0.0);
    const uint32_t n = irradiance.size();
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const double c = glm::dot(cube_direction(best_face, (x + 0.5) / n, (y + 0.5) / n), d);
            if (c > best) best = c, value = texel(cube, n, best_face, x, y);
        }
    EXPECT_NEAR(value.r, expected * best, 0.02 * expected);
}

TEST_F(IblTest, IrradianceMatchesABruteForceCpuConvolution) {
    const fs::path file = kHdr / "threejs" / "royal_esplanade_1k.hdr";
    if (!fs::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found";
    const Scene scene = map_scene(file);
    FrameResources frame(ctx(), scene, uncached());
    ASSERT_NE(frame.lighting(), nullptr);
    const vk::Cubemap& irradiance = frame.lighting()->irradiance();
    const std::vector<float> cube = read_cube_level(ctx(), irradiance, 0);
    const uint32_t n = irradiance.size();
    for (int face = 0; face < 6; ++face)
        for (auto [x, y] : {std::pair<uint32_t, uint32_t>{n / 2, n / 2}, {3, 5}, {n - 4, n / 3}}) {
            const glm::dvec3 expected = cpu_irradiance_over_pi(scene.environment.map,
                                                               cube_direction(face, (x + 0.5) / n, (y + 0.5) / n));
            const glm::dvec3 gpu = texel(cube, n, face, x, y);
            for (int ch = 0; ch < 3; ++ch)
                EXPECT_NEAR(gpu[ch], expected[ch], 0.02 * expected[ch] + 1e-4)
                    << "face " << face << " texel " << x << "," << y << " channel " << ch;
        }
}

TEST_F(IblTest, PhongChainMatchesABruteForceCpuConvolution) {
    const fs::path file = kHdr / "threejs" / "royal_esplanade_1k.hdr";
    if (!fs::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found";
    Scene scene = map_scene(file);
    Material phong;
    phong.model = ShadingModel::LambertPhong;
    scene.materials.push_back(phong);  // the chain is built only for a scene that uses it
    IblSettings settings = uncached();
    settings.phong_samples = 1024;  // the convolution itself, not the default's sampling noise
    FrameResources frame(ctx(), scene, settings);
    const vk::Cubemap& chain = frame.lighting()->phong();
    ASSERT_TRUE(chain.valid());
    ASSERT_EQ(chain.mip_levels(), 6u);
    for (uint32_t level = 0; level < chain.mip_levels(); ++level) {
        const std::vector<float> cube = read_cube_level(ctx(), chain, level);
        const uint32_t n = chain.size(level);
        const double shininess = phong_level_shininess(level);
        double worst = 0.0;
        // Every face centre, and two texels near edges and corners.
        for (auto [face, x, y] : {std::tuple<int, uint32_t, uint32_t>{0, n / 2, n / 2}, {1, n / 2, n / 2},
                                  {2, n / 2, n / 2}, {3, n / 2, n / 2}, {4, n / 2, n / 2}, {5, n / 2, n / 2},
                                  {2, 1, n - 2}, {5, n - 1, n / 3}}) {
            const glm::dvec3 r = cube_direction(face, (x + 0.5) / n, (y + 0.5) / n);
            const glm::dvec3 expected = cpu_phong(scene.environment.map, r, shininess);
            const glm::dvec3 gpu = texel(cube, n, face, x, y);
            for (int ch = 0; ch < 3; ++ch)
                worst = std::max(worst, std::abs(gpu[ch] - expected[ch]) / (expected[ch] + 1e-3));
        }
        EXPECT_LT(worst, 0.03) << "shininess " << shininess;
    }
    // Without a Lambert + Phong material there is no chain (only what the scene needs).
    FrameResources plain(ctx(), map_scene(file), uncached());
    EXPECT_FALSE(plain.lighting()->phong().valid());
}

// The cube made from OpenEXR's labelled lat-long test image: each cube texel must show
// what the lat-long pixel in its direction shows (OpenEXR's LatLongMap convention, read
// independently here), on the face Vulkan samples for that direction; mirrored or
// swapped faces fail (expect_cube_shows()).
TEST_F(IblTest, LatLongOrientationSurvivesTheCubeConversion) {
    const fs::path file = kHdr / "openexr-images" / "MultiResolution" / "OrientationLatLong.exr";
    if (!fs::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found";
    const Scene scene = map_scene(file);
    const HdrImage& map = scene.environment.map;
    FrameResources frame(ctx(), scene, uncached());
    const vk::Cubemap& source = frame.lighting()->source();
    ASSERT_TRUE(source.valid());
    // Measured: mirrored ≈ 10×, opposite face ≈ 4–5× the right mapping's error.
    expect_cube_shows(read_cube_level(ctx(), source, 0), source.size(),
                      [&](const glm::dvec3& d) { return latlong_nearest(map, d); });
}

// HDR edge cases (±65504, NaN, Inf, 10^±38) as environments: sanitised at load, they must
// leave no NaN or Inf anywhere in a frame, through every shading model and the background.
TEST_F(IblTest, EdgeCaseEnvironmentsLeaveNoNanOrInfInAFrame) {
    for (const char* name : {"AllHalfValues.exr", "BrightRingsNanInf.exr", "WideFloatRange.exr"}) {
        const fs::path file = kHdr / "openexr-images" / "TestImages" / name;
        if (!fs::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found";
        Scene scene = map_scene(file);
        Material m;
        m.metallic_factor = 0.0f;
        add_sphere(scene, glm::vec3(-1.2f, 0.0f, 0.0f), 0.5f, m);
        m.model = ShadingModel::LambertPhong;
        m.shininess = 500.0f;
        add_sphere(scene, glm::vec3(0.0f, 0.0f, 0.0f), 0.5f, m);
        m.model = ShadingModel::Refraction;
        m.two_interfaces = true;
        add_sphere(scene, glm::vec3(1.2f, 0.0f, 0.0f), 0.5f, m);
        Light sun;
        sun.intensity = 1e6f;
        scene.lights.push_back(sun);
        const StereoImages images = render_sphere(ctx(), scene);
        float brightest = 0.0f;
        for (int eye = 0; eye < 2; ++eye) {
            size_t bad = 0;
            for (float v : images.hdr[eye]) {
                bad += !std::isfinite(v);
                brightest = std::max(brightest, v);
            }
            EXPECT_EQ(bad, 0u) << name << " eye " << eye;
        }
        EXPECT_GT(brightest, 1000.0f) << name;  // the extremes did reach the frame
        EXPECT_LE(brightest, 65504.0f) << name;
    }
}

TEST_F(IblTest, SecondBuildHitsTheCacheWithIdenticalMaps) {
    Scene scene;
    scene.environment.kind = Environment::Kind::AnalyticSky;
    IblSettings settings = uncached();
    settings.cache_dir = cache();
    FrameResources first(ctx(), scene, settings);
    ASSERT_FALSE(first.lighting()->from_cache());
    ASSERT_TRUE(fs::exists(first.lighting()->cache_path()));
    FrameResources second(ctx(), scene, settings);
    EXPECT_TRUE(second.lighting()->from_cache());
    const auto& a = *first.lighting();
    const auto& b = *second.lighting();
    EXPECT_EQ(read_cube_level(ctx(), a.irradiance(), 0), read_cube_level(ctx(), b.irradiance(), 0));
    for (uint32_t level = 0; level < a.prefiltered().mip_levels(); ++level)
        EXPECT_EQ(read_cube_level(ctx(), a.prefiltered(), level), read_cube_level(ctx(), b.prefiltered(), level))
            << "level " << level;

    // Another environment is another entry.
    scene.environment.intensity = 2.0f;
    FrameResources brighter(ctx(), scene, settings);
    EXPECT_FALSE(brighter.lighting()->from_cache());
    EXPECT_NE(brighter.lighting()->cache_path(), first.lighting()->cache_path());
}

TEST_F(IblTest, CorruptOrTruncatedCacheEntryIsRebuilt) {
    Scene scene;
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(0.5f, 1.0f, 2.0f);
    IblSettings settings = uncached();
    settings.cache_dir = cache();
    fs::path file;
    std::vector<float> reference;
    {
        FrameResources frame(ctx(), scene, settings);
        file = frame.lighting()->cache_path();
        reference = read_cube_level(ctx(), frame.lighting()->irradiance(), 0);
    }
    const auto size = fs::file_size(file);
    {  // flip payload bytes in the middle
        std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
        f.seekp(std::streamoff(size / 2));
        f.write("\x13\x37\x13\x37", 4);
    }
    {
        FrameResources frame(ctx(), scene, settings);
        EXPECT_FALSE(frame.lighting()->from_cache());
        EXPECT_EQ(read_cube_level(ctx(), frame.lighting()->irradiance(), 0), reference);
    }
    FrameResources rewritten(ctx(), scene, settings);
    EXPECT_TRUE(rewritten.lighting()->from_cache());

    fs::resize_file(file, size - 100);
    FrameResources after_truncation(ctx(), scene, settings);
    EXPECT_FALSE(after_truncation.lighting()->from_cache());
    EXPECT_EQ(fs::file_size(file), size);
}

// The key covers the kernels' code: one changed word in any kernel's SPIR-V changes the
// hash, and kernels_hash() is the hash of exactly the five embedded kernels, in order.
TEST(IblCacheKey, AnyChangedKernelWordChangesTheKernelsHash) {
    const std::vector<std::vector<uint32_t>> kernels = {
        {std::begin(ibl_equirect_to_cube_comp_spv), std::end(ibl_equirect_to_cube_comp_spv)},
        {std::begin(ibl_downsample_comp_spv), std::end(ibl_downsample_comp_spv)},
        {std::begin(ibl_irradiance_comp_spv), std::end(ibl_irradiance_comp_spv)},
        {std::begin(ibl_prefilter_comp_spv), std::end(ibl_prefilter_comp_spv)},
        {std::begin(ibl_brdf_lut_comp_spv), std::end(ibl_brdf_lut_comp_spv)}};
    auto hash = [](const std::vector<std::vector<uint32_t>>& words) {
        std::vector<std::span<const uint32_t>> spans(words.begin(), words.end());
        return ibl::spirv_hash(spans);
    };
    const uint64_t original = hash(kernels);
    EXPECT_EQ(ibl::kernels_hash(), original);
    for (size_t k = 0; k < kernels.size(); ++k) {
        std::vector<std::vector<uint32_t>> changed = kernels;
        changed[k][changed[k].size() / 2] ^= 1u;
        EXPECT_NE(hash(changed), original) << "kernel " << k;
    }
    Environment env;
    env.kind = Environment::Kind::AnalyticSky;
    EXPECT_EQ(environment_key(env, uncached()), environment_key(env, uncached(), original));
    EXPECT_NE(environment_key(env, uncached(), original), environment_key(env, uncached(), original ^ 1u));
}

// An entry written by another build of the kernels (same environment and settings, other
// SPIR-V hash) is never used: the build misses, rebuilds and writes its own entry.
TEST_F(IblTest, EntryFromOtherKernelsIsAMiss) {
    Scene scene;
    scene.environment.kind = Environment::Kind::Constant;
    scene.environment.constant = glm::vec3(0.5f, 1.0f, 2.0f);
    IblSettings settings = uncached();
    settings.cache_dir = cache();
    fs::path current;
    {
        FrameResources frame(ctx(), scene, settings);
        ASSERT_FALSE(frame.lighting()->from_cache());
        current = frame.lighting()->cache_path();
    }
    // What an older build left: a valid entry under the key its kernels gave.
    const uint64_t old_key = environment_key(scene.environment, settings, ibl::kernels_hash() ^ 0x5a5a);
    const fs::path old_file = ibl::cache_file(cache(), old_key);
    ASSERT_NE(old_file, current);
    {
        std::optional<ibl::CachedMaps> maps = ibl::read_cache(current, environment_key(scene.environment, settings));
        ASSERT_TRUE(maps.has_value());
        ASSERT_TRUE(ibl::write_cache(old_file, old_key, *maps));
        ASSERT_TRUE(ibl::read_cache(old_file, old_key).has_value());
    }
    fs::remove(current);
    FrameResources rebuilt(ctx(), scene, settings);
    EXPECT_FALSE(rebuilt.lighting()->from_cache());
    EXPECT_EQ(rebuilt.lighting()->cache_path(), current);
    EXPECT_TRUE(fs::exists(current));
}

// Hermetic: the cache folder is a setting. PARALLAX_CACHE_DIR (here the test's own fresh
// folder, set by VulkanTest) wins over XDG_CACHE_HOME and HOME, and a render with the
// default settings writes its entry there.
TEST_F(IblTest, CacheFolderFollowsParallaxCacheDir) {
    EXPECT_EQ(ibl::default_cache_dir(), cache());
    const fs::path xdg = cache_root() / "xdg";
    ::setenv("XDG_CACHE_HOME", xdg.c_str(), 1);
    EXPECT_EQ(ibl::default_cache_dir(), cache());
    const std::string own = std::getenv("PARALLAX_CACHE_DIR");
    ::unsetenv("PARALLAX_CACHE_DIR");
    EXPECT_EQ(ibl::default_cache_dir(), xdg / "parallax" / "ibl");
    ::setenv("PARALLAX_CACHE_DIR", own.c_str(), 1);
    ::unsetenv("XDG_CACHE_HOME");

    Scene scene;
    scene.environment.kind = Environment::Kind::AnalyticSky;
    add_box(scene, glm::vec3(0, 0, -2), glm::vec3(1.0f), Material{});
    const StereoImages images = render_sphere(ctx(), scene);  // default IblSettings
    const fs::path entry = ibl::cache_file(cache(), environment_key(scene.environment, default_ibl_settings()));
    EXPECT_TRUE(fs::exists(entry)) << entry;
    EXPECT_FALSE(fs::exists(xdg));
}

TEST_F(IblTest, NoEnvironmentDoesNoImageBasedLighting) {
    Scene scene;
    add_box(scene, glm::vec3(0, 0, -2), glm::vec3(1.0f), Material{});
    IblSettings settings = uncached();
    settings.cache_dir = cache();
    FrameResources frame(ctx(), scene, settings);
    EXPECT_EQ(frame.lighting(), nullptr);
    EXPECT_FALSE(fs::exists(cache()));
}

}  // namespace
}  // namespace parallax::testing
