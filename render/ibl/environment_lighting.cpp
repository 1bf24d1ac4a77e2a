#include "render/ibl/environment_lighting.hpp"

#include <algorithm>
#include <bit>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <system_error>

#include <glm/gtc/packing.hpp>

#include "render/frame_uniforms.hpp"
#include "render/ibl/compute_kernel.hpp"
#include "render/ibl/ibl_cache.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/pipeline.hpp"
#include "shaders/ibl_brdf_lut.comp.spv.h"
#include "shaders/ibl_downsample.comp.spv.h"
#include "shaders/ibl_equirect_to_cube.comp.spv.h"
#include "shaders/ibl_irradiance.comp.spv.h"
#include "shaders/ibl_prefilter.comp.spv.h"

namespace parallax {
namespace {

constexpr VkFormat kCubeFormat = kIblCubeFormat;
constexpr size_t kTexelBytes = 8;
constexpr VkImageUsageFlags kCubeUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                         VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

uint32_t mip_count(uint32_t size) { return std::bit_width(size); }

size_t cube_bytes(const vk::Cubemap& cube) {
    size_t bytes = 0;
    for (uint32_t l = 0; l < cube.mip_levels(); ++l) bytes += 6ull * cube.size(l) * cube.size(l) * kTexelBytes;
    return bytes;
}

std::vector<VkBufferImageCopy> level_copies(const vk::Cubemap& cube) {
    std::vector<VkBufferImageCopy> copies;
    VkDeviceSize offset = 0;
    for (uint32_t l = 0; l < cube.mip_levels(); ++l) {
        VkBufferImageCopy copy{};
        copy.bufferOffset = offset;
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, l, 0, 6};
        copy.imageExtent = {cube.size(l), cube.size(l), 1};
        copies.push_back(copy);
        offset += 6ull * cube.size(l) * cube.size(l) * kTexelBytes;
    }
    return copies;
}

constexpr vk::ImageBarrier kReadableToCopySource{
    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
    VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT};
constexpr vk::ImageBarrier kCopySourceToReadable{
    VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT, 0,
    VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};
constexpr vk::ImageBarrier kUndefinedToGeneral{
    VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_NONE, 0,
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT | VK_ACCESS_2_SHADER_STORAGE_READ_BIT};
constexpr vk::ImageBarrier kGeneralToReadable{
    VK_IMAGE_LAYOUT_GENERAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
    VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT | VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

// Every mip of a shader-readable cube as raw texels, in level_copies() order.
std::vector<uint8_t> read_cube_bytes(vk::VulkanContext& ctx, const vk::Cubemap& cube) {
    const size_t bytes = cube_bytes(cube);
    vk::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostVisible);
    const std::vector<VkBufferImageCopy> copies = level_copies(cube);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        vk::transition(cmd, cube, kReadableToCopySource);
        vkCmdCopyImageToBuffer(cmd, cube.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(),
                               uint32_t(copies.size()), copies.data());
        vk::transition(cmd, cube, kCopySourceToReadable);
    });
    std::vector<uint8_t> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

void upload_cube_bytes(vk::VulkanContext& ctx, const vk::Cubemap& cube, const std::vector<uint8_t>& bytes) {
    vk::Buffer staging(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, vk::MemoryUse::HostVisible);
    staging.write(bytes.data(), bytes.size());
    const std::vector<VkBufferImageCopy> copies = level_copies(cube);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        vk::transition(cmd, cube, {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_NONE, 0, VK_PIPELINE_STAGE_2_COPY_BIT,
                                   VK_ACCESS_2_TRANSFER_WRITE_BIT});
        vkCmdCopyBufferToImage(cmd, staging.get(), cube.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                               uint32_t(copies.size()), copies.data());
        vk::transition(cmd, cube, {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                                   VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                   VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
}

const char* kind_name(Environment::Kind kind) {
    switch (kind) {
        case Environment::Kind::Constant: return "constant";
        case Environment::Kind::Map: return "map";
        case Environment::Kind::AnalyticSky: return "sky";
        case Environment::Kind::None: break;
    }
    return "none";
}

}  // namespace

constexpr float kPhongSummedShininess = 64.0f;

float phong_level_shininess(uint32_t level) { return kPhongTopShininess / float(1u << (2 * level)); }

IblSettings default_ibl_settings() {
    IblSettings s;
    s.cache_dir = ibl::default_cache_dir();
    return s;
}

uint32_t source_face_size(const Environment& env) {
    switch (env.kind) {
        case Environment::Kind::Map: {
            // A cube map's faces are already faces; a lat-long map's equator spans 4 faces.
            const uint32_t native = env.map.layout == MapLayout::Cube ? env.map.width : env.map.width / 4;
            return std::clamp(std::bit_ceil(std::max(native, 1u)), 32u, 512u);
        }
        case Environment::Kind::AnalyticSky: return 128;
        default: return 32;
    }
}

uint64_t environment_key(const Environment& env, const IblSettings& s) { return environment_key(env, s, ibl::kernels_hash()); }

uint64_t environment_key(const Environment& env, const IblSettings& s, uint64_t kernels) {
    uint64_t h = ibl::fnv1a(&kernels, sizeof(kernels));
    auto add = [&h](const auto& value) { h = ibl::fnv1a(&value, sizeof(value), h); };
    add(static_cast<int>(env.kind));
    add(env.constant);
    add(env.intensity);
    add(env.sun_direction);
    add(source_face_size(env));
    for (uint32_t v : {s.source_samples, s.irradiance_size, s.irradiance_source_size, s.prefilter_levels,
                       s.prefilter_samples, uint32_t(s.phong_chain), s.phong_levels, s.phong_samples})
        add(v);
    if (env.kind == Environment::Kind::Map) {
        add(env.map.width);
        add(env.map.height);
        add(static_cast<int>(env.map.layout));  // the same pixels as another layout are another sphere
        h = ibl::fnv1a(env.map.rgba.data(), env.map.rgba.size() * sizeof(float), h);
    }
    return h;
}

EnvironmentLighting::EnvironmentLighting(vk::VulkanContext& ctx, const Environment& env, VkBuffer frame_uniforms,
                                         VkImageView equirect, VkSampler equirect_sampler, const IblSettings& settings)
    : settings_(settings) {
    const auto start = Clock::now();
    const uint32_t face = source_face_size(env);
    // The prefiltered chain keeps one level per roughness step; its top level is the
    // source resolution (roughness 0 is a mirror), at least 2^(levels-1) texels.
    const uint32_t prefilter_size = std::max(face, 1u << (settings.prefilter_levels - 1));
    irradiance_ = vk::Cubemap(ctx, kCubeFormat, settings.irradiance_size, 1, kCubeUsage);
    prefiltered_ = vk::Cubemap(ctx, kCubeFormat, prefilter_size, settings.prefilter_levels, kCubeUsage);
    if (settings.phong_chain) {
        // Shininess 1024's lobe is ≈ 2° wide: 128² faces (0.7° texels) resolve it; each
        // level below is 4× less shiny, twice as wide, and gets half the size.
        const uint32_t top = std::clamp(face, 1u << (settings.phong_levels - 1), 128u);
        phong_ = vk::Cubemap(ctx, kCubeFormat, top, settings.phong_levels, kCubeUsage);
    }
    cube_sampler_ = vk::make_sampler(ctx.device(), VK_FILTER_LINEAR, VK_FILTER_LINEAR,
                                     VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                     VK_LOD_CLAMP_NONE);
    key_ = environment_key(env, settings);
    if (!settings.cache_dir.empty()) cache_path_ = ibl::cache_file(settings.cache_dir, key_);
    // Only a large map takes long enough (seconds on lavapipe) to deserve progress lines.
    verbose_ = settings.progress && face >= 256;

    from_cache_ = load_cache(ctx);
    if (!from_cache_) {
        if (verbose_)
            std::fprintf(stderr, "ibl: pre-convolving the %s environment (%u² cube faces)%s\n", kind_name(env.kind),
                         face, cache_path_.empty() ? "" : ", once: cached for the next run");
        build(ctx, frame_uniforms, equirect, equirect_sampler, face);
        store_cache(ctx);
    }
    build_brdf_lut(ctx);
    build_ms_ = ms_since(start);
    if (verbose_) std::fprintf(stderr, "ibl: ready in %.2f s\n", build_ms_ / 1000.0);
}

void EnvironmentLighting::build(vk::VulkanContext& ctx, VkBuffer frame_uniforms, VkImageView equirect,
                                VkSampler equirect_sampler, uint32_t face) {
    VkDevice device = ctx.device();
    source_ = vk::Cubemap(ctx, kCubeFormat, face, mip_count(face), kCubeUsage);
    const VkDescriptorType storage = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
    const VkDescriptorType sampled = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

    // Each stage is its own submit so that progress can be reported between them.
    auto stage = [&](const char* what, auto&& record) {
        const auto t = Clock::now();
        ctx.submit_and_wait(record);
        if (verbose_) std::fprintf(stderr, "ibl:   %-12s %7.0f ms\n", what, ms_since(t));
    };

    {
        const VkDescriptorType types[] = {VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, sampled, storage};
        ibl::ComputeKernel to_cube(device, ibl_equirect_to_cube_comp_spv, types, 8, 1);
        VkDescriptorSet set = to_cube.new_set();
        to_cube.write_buffer(set, 0, frame_uniforms, sizeof(FrameUniforms));
        to_cube.write_sampled(set, 1, equirect, equirect_sampler, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
        to_cube.write_storage(set, 2, source_.mip_view(0));
        const VkDescriptorType down_types[] = {storage, storage};
        ibl::ComputeKernel down(device, ibl_downsample_comp_spv, down_types, 4, source_.mip_levels());
        stage("cube", [&](VkCommandBuffer cmd) {
            vk::transition(cmd, source_, kUndefinedToGeneral);
            const uint32_t push[2] = {face, settings_.source_samples};
            to_cube.dispatch(cmd, set, push, face, face, 6);
            for (uint32_t l = 1; l < source_.mip_levels(); ++l) {
                ibl::compute_barrier(cmd);
                VkDescriptorSet s = down.new_set();
                down.write_storage(s, 0, source_.mip_view(l - 1));
                down.write_storage(s, 1, source_.mip_view(l));
                const uint32_t size = source_.size(l);
                down.dispatch(cmd, s, &size, size, size, 6);
            }
            ibl::compute_barrier(cmd);
        });
    }
    {
        const VkDescriptorType types[] = {storage, storage};
        ibl::ComputeKernel irradiance(device, ibl_irradiance_comp_spv, types, 12, 1);
        const uint32_t source_size = std::min({settings_.irradiance_source_size, face, 32u});
        VkDescriptorSet set = irradiance.new_set();
        irradiance.write_storage(set, 0, source_.mip_view(mip_count(face) - mip_count(source_size)));
        irradiance.write_storage(set, 1, irradiance_.mip_view(0));
        stage("irradiance", [&](VkCommandBuffer cmd) {
            vk::transition(cmd, irradiance_, kUndefinedToGeneral);
            const struct {
                uint32_t size, source_size;
                float shininess;  // 1: the cosine lobe, E/π
            } push{settings_.irradiance_size, source_size, 1.0f};
            irradiance.dispatch(cmd, set, &push, settings_.irradiance_size, settings_.irradiance_size, 6);
            vk::transition(cmd, irradiance_, kGeneralToReadable);
        });
    }
    {
        const VkDescriptorType types[] = {sampled, storage};
        const uint32_t levels = prefiltered_.mip_levels() + phong_.mip_levels();
        ibl::ComputeKernel prefilter(device, ibl_prefilter_comp_spv, types, 20, levels);
        vk::Handle<VkSampler> trilinear = vk::make_sampler(device, VK_FILTER_LINEAR, VK_FILTER_LINEAR,
                                                           VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                                           VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_LOD_CLAMP_NONE);
        stage("prefilter", [&](VkCommandBuffer cmd) {
            vk::transition(cmd, prefiltered_, kUndefinedToGeneral);
            for (uint32_t l = 0; l < prefiltered_.mip_levels(); ++l) {
                const float roughness = float(l) / float(std::max(prefiltered_.mip_levels() - 1, 1u));
                dispatch_sampled_level(cmd, prefilter, trilinear, prefiltered_, l, roughness, 0.0f, face);
            }
            vk::transition(cmd, prefiltered_, kGeneralToReadable);
            if (!phong_.valid()) vk::transition(cmd, source_, kGeneralToReadable);
        });
        if (phong_.valid()) {
            const VkDescriptorType brute_types[] = {storage, storage};
            ibl::ComputeKernel brute(device, ibl_irradiance_comp_spv, brute_types, 12, phong_.mip_levels());
            stage("phong", [&](VkCommandBuffer cmd) {
                record_phong_chain(cmd, prefilter, brute, trilinear, face);
                vk::transition(cmd, source_, kGeneralToReadable);
            });
        }
    }
}

// One level of a glossy chain by importance sampling (ibl_prefilter.comp): GGX at
// `roughness`, or the Phong lobe when `shininess` > 0.
void EnvironmentLighting::dispatch_sampled_level(VkCommandBuffer cmd, ibl::ComputeKernel& kernel, VkSampler trilinear,
                                                 const vk::Cubemap& target, uint32_t level, float roughness,
                                                 float shininess, uint32_t face) {
    VkDescriptorSet set = kernel.new_set();
    kernel.write_sampled(set, 0, source_.cube_view(), trilinear, VK_IMAGE_LAYOUT_GENERAL);
    kernel.write_storage(set, 1, target.mip_view(level));
    const struct {
        uint32_t size, samples;
        float roughness, source_size, shininess;
    } push{target.size(level), shininess > 0.0f ? settings_.phong_samples : settings_.prefilter_samples, roughness,
           float(face), shininess};
    kernel.dispatch(cmd, set, &push, push.size, push.size, 6);
}

// Level l holds shininess phong_level_shininess(l). Wide lobes (s ≤ 64, ≥ 7° across) are
// summed exactly over the 32² source level, like the irradiance: sampling them reads
// coarse mips where a small bright source (the sun) is hit by a handful of samples, which
// measured 6–11% off the brute-force CPU sum even at 1024 samples (summed: < 1%). Narrow
// lobes need the fine levels and are importance sampled.
void EnvironmentLighting::record_phong_chain(VkCommandBuffer cmd, ibl::ComputeKernel& sampled,
                                             ibl::ComputeKernel& brute, VkSampler trilinear, uint32_t face) {
    const uint32_t source_size = std::min(face, 32u);
    vk::transition(cmd, phong_, kUndefinedToGeneral);
    for (uint32_t l = 0; l < phong_.mip_levels(); ++l) {
        const float shininess = phong_level_shininess(l);
        if (shininess > kPhongSummedShininess) {
            dispatch_sampled_level(cmd, sampled, trilinear, phong_, l, 0.0f, shininess, face);
            continue;
        }
        VkDescriptorSet set = brute.new_set();
        brute.write_storage(set, 0, source_.mip_view(mip_count(face) - mip_count(source_size)));
        brute.write_storage(set, 1, phong_.mip_view(l));
        const struct {
            uint32_t size, source_size;
            float shininess;
        } push{phong_.size(l), source_size, shininess};
        brute.dispatch(cmd, set, &push, push.size, push.size, 6);
    }
    vk::transition(cmd, phong_, kGeneralToReadable);
}

void EnvironmentLighting::build_brdf_lut(vk::VulkanContext& ctx) {
    const uint32_t size = settings_.lut_size;
    brdf_lut_ = vk::Image(ctx, vk::ImageInfo{kIblLutFormat, {size, size}, 1, 1,
                                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                                 VK_IMAGE_USAGE_TRANSFER_SRC_BIT});
    const VkDescriptorType types[] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
    ibl::ComputeKernel lut(ctx.device(), ibl_brdf_lut_comp_spv, types, 8, 1);
    VkDescriptorSet set = lut.new_set();
    lut.write_storage(set, 0, brdf_lut_.view());
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        vk::transition(cmd, brdf_lut_, kUndefinedToGeneral);
        const uint32_t push[2] = {size, settings_.lut_samples};
        lut.dispatch(cmd, set, push, size, size, 1);
        vk::transition(cmd, brdf_lut_, kGeneralToReadable);
    });
}

bool EnvironmentLighting::load_cache(vk::VulkanContext& ctx) {
    std::error_code ec;  // an unreadable cache folder is a miss, not an error
    if (cache_path_.empty() || !std::filesystem::exists(cache_path_, ec)) return false;
    std::optional<ibl::CachedMaps> maps = ibl::read_cache(cache_path_, key_);
    if (!maps || maps->irradiance_size != irradiance_.size() || maps->prefilter_size != prefiltered_.size() ||
        maps->prefilter_levels != prefiltered_.mip_levels() || maps->irradiance.size() != cube_bytes(irradiance_) ||
        maps->prefiltered.size() != cube_bytes(prefiltered_) ||
        maps->phong.size() != (phong_.valid() ? cube_bytes(phong_) : 0)) {
        if (settings_.progress)
            std::fprintf(stderr, "ibl: ignoring unreadable cache entry %s, rebuilding\n", cache_path_.string().c_str());
        return false;
    }
    upload_cube_bytes(ctx, irradiance_, maps->irradiance);
    upload_cube_bytes(ctx, prefiltered_, maps->prefiltered);
    if (phong_.valid()) upload_cube_bytes(ctx, phong_, maps->phong);
    return true;
}

void EnvironmentLighting::store_cache(vk::VulkanContext& ctx) {
    if (cache_path_.empty()) return;
    ibl::CachedMaps maps;
    maps.irradiance_size = irradiance_.size();
    maps.prefilter_size = prefiltered_.size();
    maps.prefilter_levels = prefiltered_.mip_levels();
    maps.irradiance = read_cube_bytes(ctx, irradiance_);
    maps.prefiltered = read_cube_bytes(ctx, prefiltered_);
    if (phong_.valid()) maps.phong = read_cube_bytes(ctx, phong_);
    if (!ibl::write_cache(cache_path_, key_, maps) && settings_.progress)
        std::fprintf(stderr, "ibl: cannot write cache entry %s (continuing without)\n", cache_path_.string().c_str());
}

std::vector<float> read_cube_level(vk::VulkanContext& ctx, const vk::Cubemap& cube, uint32_t level) {
    const std::vector<uint8_t> bytes = read_cube_bytes(ctx, cube);
    size_t offset = 0;
    for (uint32_t l = 0; l < level; ++l) offset += 6ull * cube.size(l) * cube.size(l) * kTexelBytes;
    const size_t texels = 6ull * cube.size(level) * cube.size(level);
    std::vector<float> out(texels * 4);
    for (size_t i = 0; i < out.size(); ++i) {
        uint16_t h;
        std::memcpy(&h, &bytes[offset + 2 * i], 2);
        out[i] = glm::unpackHalf1x16(h);
    }
    return out;
}

}  // namespace parallax
