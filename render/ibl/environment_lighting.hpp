#pragma once
// Image-based lighting, precomputed once per environment before the first frame
// (docs/rendering.md, "Image-based lighting"): the environment as a cube, a diffuse
// irradiance cube (E/π), a GGX pre-filtered specular cube (one mip per roughness) and the
// split-sum BRDF table. The two cubes are loaded from the disk cache when an entry for the
// same environment and settings exists; otherwise built on the GPU and written there.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "render/scene/scene.hpp"
#include "render/vk/cubemap.hpp"
#include "render/vk/image.hpp"

namespace parallax {

namespace ibl {
class ComputeKernel;
}

struct IblSettings {
    std::filesystem::path cache_dir;       // empty: no disk cache
    uint32_t source_samples = 4;           // per axis per source texel (equirect → cube)
    uint32_t irradiance_size = 32;         // face texels
    uint32_t irradiance_source_size = 32;  // source level integrated by brute force (≤ 32)
    uint32_t prefilter_levels = 6;         // roughness 0, 0.2, ... 1
    uint32_t prefilter_samples = 512;      // GGX samples per texel (measured: docs/performance.md)
    // The Phong pre-convolved chain (algorithms digest 2.3), built only when a material uses
    // the Lambert + Phong model: level k holds shininess kPhongTopShininess / 4^k.
    bool phong_chain = false;
    uint32_t phong_levels = 6;      // shininess 1024, 256, 64, 16, 4, 1
    uint32_t phong_samples = 512;   // Phong-lobe samples per texel (narrow lobes only)
    uint32_t lut_size = 64;
    // 2048: worst error 0.032 at grazing n·v against a quadrature (256: 0.094), for ~0.45 s
    // more at every start on this machine (docs/rendering.md, "CPU references").
    uint32_t lut_samples = 2048;
    bool progress = true;                  // stderr lines while a large map is built
};
// Shininess of the Phong chain's level 0 (mirrored as PHONG_TOP_SHININESS in shaders/brdf.glsl).
constexpr float kPhongTopShininess = 1024.0f;

// The texel formats the forward pass fetches per pixel (the roofline counts them).
constexpr VkFormat kIblCubeFormat = VK_FORMAT_R16G16B16A16_SFLOAT;  // irradiance, pre-filtered, Phong cubes
constexpr VkFormat kIblLutFormat = VK_FORMAT_R16G16B16A16_SFLOAT;   // split-sum BRDF table

// The shininess level `level` of the Phong chain holds.
float phong_level_shininess(uint32_t level);

// The settings the renderer uses: defaults, cached under ibl::default_cache_dir().
IblSettings default_ibl_settings();

// Source cube face size for an environment: a quarter of a map's width (about its own
// resolution at the face centres), within [32, 512]; small for constant, 128 for the sky.
uint32_t source_face_size(const Environment& env);

class EnvironmentLighting {
public:
    // `frame_uniforms` must already hold the environment's parameters (environment.glsl
    // reads kind, constant, intensity and sun from it); `equirect` is the map (or a stand-in).
    EnvironmentLighting(vk::VulkanContext& ctx, const Environment& env, VkBuffer frame_uniforms, VkImageView equirect,
                        VkSampler equirect_sampler, const IblSettings& settings);

    VkImageView irradiance_view() const { return irradiance_.cube_view(); }
    VkImageView prefiltered_view() const { return prefiltered_.cube_view(); }
    VkImageView brdf_lut_view() const { return brdf_lut_.view(); }
    // The Phong chain; the GGX cube stands in when it was not asked for (never sampled then).
    VkImageView phong_view() const { return phong_.valid() ? phong_.cube_view() : prefiltered_.cube_view(); }
    const vk::Cubemap& phong() const { return phong_; }
    VkSampler cube_sampler() const { return cube_sampler_; }
    const vk::Cubemap& irradiance() const { return irradiance_; }
    const vk::Cubemap& prefiltered() const { return prefiltered_; }
    const vk::Image& brdf_lut() const { return brdf_lut_; }
    // The environment as a cube (only when built here, not when loaded from the cache).
    const vk::Cubemap& source() const { return source_; }

    bool from_cache() const { return from_cache_; }
    uint64_t key() const { return key_; }
    const std::filesystem::path& cache_path() const { return cache_path_; }
    double build_ms() const { return build_ms_; }

private:
    void build(vk::VulkanContext& ctx, VkBuffer frame_uniforms, VkImageView equirect, VkSampler equirect_sampler,
               uint32_t face);
    void build_brdf_lut(vk::VulkanContext& ctx);
    void dispatch_sampled_level(VkCommandBuffer cmd, ibl::ComputeKernel& kernel, VkSampler trilinear,
                                const vk::Cubemap& target, uint32_t level, float roughness, float shininess,
                                uint32_t face);
    void record_phong_chain(VkCommandBuffer cmd, ibl::ComputeKernel& sampled, ibl::ComputeKernel& brute,
                            VkSampler trilinear, uint32_t face);
    bool load_cache(vk::VulkanContext& ctx);
    void store_cache(vk::VulkanContext& ctx);

    IblSettings settings_;
    bool verbose_ = false;
    vk::Cubemap source_;
    vk::Cubemap irradiance_;
    vk::Cubemap prefiltered_;
    vk::Cubemap phong_;  // empty unless settings.phong_chain
    vk::Image brdf_lut_;
    vk::Handle<VkSampler> cube_sampler_;
    bool from_cache_ = false;
    uint64_t key_ = 0;
    std::filesystem::path cache_path_;
    double build_ms_ = 0.0;
};

// Content key of an environment and the settings: what the cached maps depend on,
// including the kernels that compute them (ibl::kernels_hash(), or `kernels` given).
uint64_t environment_key(const Environment& env, const IblSettings& settings);
uint64_t environment_key(const Environment& env, const IblSettings& settings, uint64_t kernels);

// Every texel of one mip of a cube as linear RGBA floats (face-major, rows top to bottom),
// for tests; the cube must be in SHADER_READ_ONLY_OPTIMAL and is left there.
std::vector<float> read_cube_level(vk::VulkanContext& ctx, const vk::Cubemap& cube, uint32_t level);

}  // namespace parallax
