#pragma once
// Shared by the render tests: a validated device, small headsets, hand-built scenes,
// and pixel measurements.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "render/hmd/hmd_profile.hpp"
#include "render/scene/procedural_mesh.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::testing {

// Every render test owns a device with validation on; any message fails the test. It
// also owns a fresh, empty IBL cache folder: PARALLAX_CACHE_DIR points there for the test
// (renders with default settings cache under it, never in ~/.cache) and it is removed after.
class VulkanTest : public ::testing::Test {
protected:
    void SetUp() override;
    void TearDown() override;
    vk::VulkanContext& ctx() { return *ctx_; }
    const std::filesystem::path& cache_root() const { return cache_root_; }

private:
    std::unique_ptr<vk::VulkanContext> ctx_;
    std::filesystem::path cache_root_;
    std::optional<std::string> previous_cache_root_;
};

// Whether this device renders multiview view 1 correctly (render/multiview_probe.hpp;
// lavapipe does not: docs/rendering.md). Pixel assertions in multiview need it; the
// passes still run there with validation on.
bool multiview_renders_correctly(vk::VulkanContext& ctx);

// A small headset: `width`×`height` per eye, the given per-eye fovs, no distortion.
HmdProfile small_hmd(uint32_t width, uint32_t height, const EyeFov& left, const EyeFov& right, float ipd = 0.064f);
// vive-90 (asymmetric per-eye fovs, k1/k2, chroma) at 2/5 of its panel (432×480 per eye),
// no IPD, so that both eyes look at a feature along the same direction.
HmdProfile vive_at_two_fifths();

// A square of side `size` in the plane z = centre.z (parallel to an unrotated eye's image
// plane), emitting `radiance`; added as its own primitive and instance.
void add_emissive_square(Scene& scene, const glm::vec3& centre, float size, const glm::vec3& radiance);

// An axis-aligned box with its own material (24 vertices, outward normals).
void add_box(Scene& scene, const glm::vec3& centre, const glm::vec3& size, const Material& material);

// A procedural_mesh mesh as one primitive with its own material and one instance placed by
// `world`; `bounds_min`/`bounds_max` are the mesh's own.
void add_mesh(Scene& scene, const MeshData& mesh, const Material& material, const glm::mat4& world,
              const glm::vec3& bounds_min, const glm::vec3& bounds_max);

// A UV sphere (procedural_mesh's make_sphere, 64 × 32) of `radius` with its own material.
void add_sphere(Scene& scene, const glm::vec3& centre, float radius, const Material& material);

// Boxes at several depths under a directional light in a constant environment.
Scene lit_boxes_scene();

// Largest per-channel difference between two images of the same size, in 1/255 steps
// for RGBA8 or in absolute units for float.
int max_channel_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b);
float max_channel_difference(const std::vector<float>& a, const std::vector<float>& b);

// Writes the panel images to <build>/test-output/<name>_{left,right}.png for a look.
void save_panels(const StereoImages& images, const std::string& name);

struct Centroid {
    double col = 0.0, row = 0.0, weight = 0.0;
};
// Luminance-weighted centroid (pixel centres at +0.5) of pixels brighter than `threshold`.
Centroid bright_centroid(const std::vector<float>& rgba, uint32_t width, uint32_t height, float threshold);

// Why multiview's right eye (view 1) cannot be judged on this device, when the multiview
// probe finds it renders view 1 wrongly (docs/rendering.md, "Multiview on lavapipe"); for
// GTEST_SKIP. nullopt where multiview agrees with two-pass.
std::optional<std::string> multiview_view1_skip_reason(vk::VulkanContext& ctx);

StereoImages render_once(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, const Pose& head,
                         RendererOptions options);

// A sphere of radius 1 at the origin seen from (0, 0, 3) down −Z: square 64-pixel eyes,
// tan half-fov 0.4, no IPD (both eyes see the same), two-pass, HDR kept, no distortion.
struct SphereView {
    static constexpr uint32_t kSize = 64;
    static HmdProfile hmd();
    static RendererOptions options();
    static Pose head();  // at (0, 0, 3), looking down −Z
};
StereoImages render_sphere(vk::VulkanContext& ctx, const Scene& scene, const RendererOptions& options = SphereView::options());

// Worst relative error from `expected` over the pixels well inside the sphere's outline
// (the disc checked is 12 px of the sphere's ≈ 22 px radius).
double worst_inside_disc(const StereoImages& images, double expected);

// The white furnace: a sphere of `material` in a constant environment of radiance 1.
Scene furnace(const Material& material);

}  // namespace parallax::testing
