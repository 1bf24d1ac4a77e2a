// `parallax bench --roofline` and the measuring code behind it (render/roofline.cpp): the
// fit, the forward pass's fetch count, and the real binary's JSON on the real device
// (validation on). Timings are compared only as ratios within one run.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/roofline.hpp"
#include "render/scene/scene_loader.hpp"
#include "render/stereo_renderer.hpp"
#include "tests/cli_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

TEST(RooflineFit, RecoversALineAndBuildsBoundsFromIt) {
    const FetchLine line = fit_line({{0, 2.0}, {1, 2.5}, {3, 3.5}, {8, 6.0}});
    EXPECT_NEAR(line.fixed_ms, 2.0, 1e-12);
    EXPECT_NEAR(line.per_fetch_ms, 0.5, 1e-12);
    FullscreenCosts costs;
    costs.trivial_ms = 2.0;
    costs.rgba8 = line;
    costs.rgba16f = fit_line({{0, 2.0}, {8, 18.0}});
    EXPECT_NEAR(costs.bound_ms({3, 0}), 3.5, 1e-12);
    EXPECT_NEAR(costs.bound_ms({1, 2}), 2.0 + 0.5 + 4.0, 1e-12);
    EXPECT_THROW(fit_line({{3, 1.0}}), std::logic_error);
}

TEST(RooflineFit, TexelClassesFollowTexelSize) {
    EXPECT_EQ(texel_class(VK_FORMAT_R8G8B8A8_SRGB), TexelClass::Rgba8);
    EXPECT_EQ(texel_class(VK_FORMAT_E5B9G9R9_UFLOAT_PACK32), TexelClass::Rgba8);
    EXPECT_EQ(texel_class(VK_FORMAT_B10G11R11_UFLOAT_PACK32), TexelClass::Rgba8);
    EXPECT_EQ(texel_class(VK_FORMAT_R16G16B16A16_SFLOAT), TexelClass::Rgba16f);
}

class RooflineWorkTest : public testing::VulkanTest {
protected:
    // The frame's work for `scene` on a small 64 × 64 headset, the head at 1.6 m.
    RooflineWork work_of(const Scene& scene) {
        const HmdProfile hmd = testing::small_hmd(64, 64, {-0.8f, 0.8f, 0.8f, -0.8f}, {-0.8f, 0.8f, 0.8f, -0.8f});
        StereoRenderer renderer(ctx(), hmd, scene, RendererOptions{});
        Pose head;
        head.position = {0.0, 1.6, 0.0};
        return renderer.roofline_work(head);
    }
};

const PassWork* find_pass(const RooflineWork& work, const std::string& name) {
    for (const PassWork& p : work.passes)
        if (p.pass == name) return &p;
    return nullptr;
}

// The default scene: metallic-roughness materials without textures in an analytic sky:
// irradiance, BRDF table and the trilinear pre-filtered cube, all RGBA16F, per pixel.
TEST_F(RooflineWorkTest, CountsTheForwardShadersFetchesAndTheFramesTriangles) {
    const Scene scene = make_default_scene();
    const RooflineWork work = work_of(scene);
    const PassWork* forward = find_pass(work, "forward");
    ASSERT_NE(forward, nullptr);
    EXPECT_EQ(forward->fetches.rgba16f, 4u);
    EXPECT_EQ(forward->fetches.rgba8, 0u);
    EXPECT_TRUE(forward->triangles);
    EXPECT_EQ(forward->extent.width, 64u);
    EXPECT_GT(work.triangles.count(), 100u);
    EXPECT_LT(work.triangles.count(), scene.indices.size() * scene.instances.size());

    // A textured material adds its textures, two bilinear fetches (trilinear) each.
    Scene textured = scene;
    textured.images.push_back({2, 2, std::vector<uint8_t>(16, 200)});
    textured.textures.push_back(Texture{});
    textured.textures.back().image = 0;
    for (Material& m : textured.materials) m.base_color_texture = 0;
    const RooflineWork textured_work = work_of(textured);  // outlives the pointer
    const PassWork* textured_forward = find_pass(textured_work, "forward");
    ASSERT_NE(textured_forward, nullptr);
    EXPECT_EQ(textured_forward->fetches.rgba8, 2u);
    EXPECT_EQ(textured_forward->fetches.rgba16f, 4u);

    // A shadowed sun adds its PCF kernel, read 2×2 per textureGather: (r + 1)² gathers for
    // (2r + 1)² taps (shadow_sampling.glsl), of D16 texels, counted at the RGBA8 cost.
    for (int radius : {1, 2}) {
        Scene shadowed = scene;
        Light sun;
        sun.direction = glm::normalize(glm::vec3(-0.5f, -0.75f, -0.44f));
        sun.shadow.enabled = true;
        sun.shadow.cascades = 2;
        sun.shadow.resolution = 256;
        sun.shadow.pcf_radius = radius;
        shadowed.lights.push_back(sun);
        const RooflineWork shadowed_work = work_of(shadowed);  // outlives the pointer
        const PassWork* shadowed_forward = find_pass(shadowed_work, "forward");
        ASSERT_NE(shadowed_forward, nullptr);
        EXPECT_EQ(shadowed_forward->fetches.rgba8, uint32_t((radius + 1) * (radius + 1))) << "radius " << radius;
        EXPECT_EQ(shadowed_forward->fetches.rgba16f, 4u);
    }
}

// The HDR chain's ¼-size passes: the meter and the bright pass read their 4×4 block (16
// RGBA16F texels), each blur one bilinear fetch per tap; the composite its HDR pixel and the glare.
TEST_F(RooflineWorkTest, CountsTheHdrChainsFetches) {
    Scene scene = make_default_scene();
    scene.effects.tonemap = TonemapEffect{};
    scene.effects.bloom = BloomEffect{};
    scene.effects.bloom->taps = 7;
    const RooflineWork work = work_of(scene);
    for (const char* name : {"luminance", "bloom_bright"}) {
        const PassWork* pass = find_pass(work, name);
        ASSERT_NE(pass, nullptr) << name;
        EXPECT_EQ(pass->fetches.rgba16f, 16u) << name;
        EXPECT_EQ(pass->extent.width, 16u) << name;
    }
    for (const char* name : {"bloom_blur_x", "bloom_blur_y"}) {
        const PassWork* pass = find_pass(work, name);
        ASSERT_NE(pass, nullptr) << name;
        EXPECT_EQ(pass->fetches.rgba16f, 7u) << name;
    }
    const PassWork* composite = find_pass(work, "composite");
    ASSERT_NE(composite, nullptr);
    EXPECT_EQ(composite->fetches.rgba16f, 2u);
    EXPECT_EQ(composite->extent.width, 64u);
}

class RooflineCliTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("parallax_roofline_" + std::to_string(::getpid()));
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    void TearDown() override { fs::remove_all(dir_); }
    fs::path dir_;
};

bool finite_positive(const nlohmann::json& value) {
    return value.is_number() && std::isfinite(value.get<double>()) && value.get<double>() > 0.0;
}

TEST_F(RooflineCliTest, BenchWritesEveryPasssBoundAndRatio) {
    const fs::path json = dir_ / "bench.json";
    const auto run = testing::run_parallax("bench --roofline --frames 8 --scale 0.25 --json " + json.string(), dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json report = nlohmann::json::parse(testing::slurp(json));
    ASSERT_TRUE(report.contains("roofline")) << report.dump(2);
    const nlohmann::json& roofline = report["roofline"];

    for (const char* pass : {"forward", "lens_mesh"}) {  // lens_mesh: the default panel pass
        SCOPED_TRACE(pass);
        ASSERT_TRUE(roofline["passes"].contains(pass)) << roofline.dump(2);
        const nlohmann::json& p = roofline["passes"][pass];
        EXPECT_TRUE(finite_positive(p["bound_ms"])) << p.dump();
        EXPECT_TRUE(finite_positive(p["pass_ms"])) << p.dump();
        EXPECT_TRUE(finite_positive(p["ratio"])) << p.dump();
        EXPECT_NEAR(p["ratio"].get<double>(), p["pass_ms"].get<double>() / p["bound_ms"].get<double>(), 1e-9);
        EXPECT_FALSE(p["construction"].get<std::string>().empty());
    }
    // The forward bound holds its triangles: more than their depth-only pass alone.
    EXPECT_TRUE(finite_positive(roofline["depth_only"]["ms"]));
    EXPECT_GT(roofline["passes"]["forward"]["bound_ms"].get<double>(), roofline["depth_only"]["ms"].get<double>());
    EXPECT_GT(roofline["depth_only"]["triangles_per_eye"].get<int>(), 0);

    // Measured in this run: eight fetches per pixel cost more than one, for both source
    // formats at every probed size (a ratio, not a time threshold).
    ASSERT_FALSE(roofline["fullscreen"].empty());
    for (const nlohmann::json& probe : roofline["fullscreen"]) {
        EXPECT_TRUE(finite_positive(probe["trivial_ms"]));
        for (const char* format : {"rgba8", "rgba16f"}) {
            SCOPED_TRACE(format);
            const nlohmann::json& measured = probe[format]["measured_ms"];
            for (const char* k : {"1", "3", "8"}) EXPECT_TRUE(finite_positive(measured[k])) << probe.dump();
            EXPECT_GT(measured["8"].get<double>() / measured["1"].get<double>(), 1.0) << probe.dump();
            EXPECT_TRUE(finite_positive(probe[format]["per_fetch_ms"])) << probe.dump();
        }
    }
    EXPECT_GT(report["multiview"]["forward_draw_calls"].get<double>(), 0.0);
    EXPECT_GT(report["multiview"]["forward_descriptor_binds"].get<double>(), 0.0);
    // Two-pass records the forward pass once per eye: twice the draw calls.
    EXPECT_EQ(report["two_pass"]["forward_draw_calls"].get<double>(),
              2.0 * report["multiview"]["forward_draw_calls"].get<double>());
}

TEST_F(RooflineCliTest, WithoutTheFlagThereIsNoRoofline) {
    const fs::path json = dir_ / "bench.json";
    const auto run = testing::run_parallax("bench --frames 1 --scale 0.25 --json " + json.string(), dir_);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_FALSE(nlohmann::json::parse(testing::slurp(json)).contains("roofline"));
}

}  // namespace
}  // namespace parallax
