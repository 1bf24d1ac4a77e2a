#pragma once
// What every pass of a frame shares: the per-frame uniform buffer, the environment map and
// its image-based lighting (1×1 black stand-ins when the scene has no environment, so
// layouts never change with the scene and such a scene does no IBL work at all).
#include <array>
#include <memory>

#include "render/frame_uniforms.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/ibl/environment_lighting.hpp"
#include "render/passes/fullscreen_quad.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_views.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax {

class FrameResources {
public:
    // Runs (or loads from the cache) the IBL precomputation when the scene has an environment.
    FrameResources(vk::VulkanContext& ctx, const Scene& scene, const IblSettings& ibl = default_ibl_settings());

    // Writes the uniform block for this frame's eyes (host-visible, read at submit).
    void update(const std::array<EyeView, 2>& eyes, const HmdProfile& hmd, bool distortion, float uv_scale_x,
                float uv_scale_y);
    // This frame's shadow cascades; written with the next update().
    void set_shadows(const GpuShadows& shadows) { data_.shadows = shadows; }
    // This frame's spot-light shadow map; written with the next update().
    void set_spot_shadow(const GpuSpotShadow& shadow) { data_.spot_shadow = shadow; }
    // Each eye's view-projection one frame earlier (motion blur); written with the next update().
    void set_previous_view_projection(const std::array<glm::mat4, 2>& vp) {
        for (size_t e = 0; e < 2; ++e) data_.previous_view_projection[e] = vp[e];
    }
    // Rotation-only timewarp from the rendered head orientation to the displayed one.
    void set_timewarp(const glm::dquat& rendered, const glm::dquat& displayed);

    VkBuffer uniforms() const { return uniforms_.get(); }
    VkImageView environment_view() const { return environment_.view(); }
    VkSampler environment_sampler() const { return environment_sampler_; }
    VkSampler linear_clamp_sampler() const { return linear_clamp_; }
    // For depth images (no linear filtering) and texelFetch-only inputs.
    VkSampler nearest_clamp_sampler() const { return nearest_clamp_; }
    const FullscreenQuad& fullscreen_quad() const { return fullscreen_quad_; }
    const FrameUniforms& data() const { return data_; }
    // Bytes written from the host into the uniform block since construction: the frames'
    // only per-frame uploads (geometry and textures are uploaded once, at set-up).
    uint64_t uploaded_bytes() const { return uploaded_bytes_; }
    // Image-based lighting: irradiance (E/π) and pre-filtered cubes, split-sum table.
    VkImageView irradiance_view() const;
    VkImageView prefiltered_view() const;
    VkImageView brdf_lut_view() const;
    // The Phong pre-convolved chain (a stand-in unless a material uses Lambert + Phong).
    VkImageView phong_view() const;
    VkSampler ibl_sampler() const { return ibl_sampler_; }
    // Null when the scene has no environment (no IBL was computed).
    const EnvironmentLighting* lighting() const { return lighting_.get(); }

private:
    void set_environment(const Scene& scene);
    void set_lights(const Scene& scene);
    void make_standins(vk::VulkanContext& ctx);
    void write_uniforms();

    FrameUniforms data_{};
    uint64_t uploaded_bytes_ = 0;
    vk::Buffer uniforms_;
    FullscreenQuad fullscreen_quad_;
    vk::Image environment_;
    vk::Handle<VkSampler> environment_sampler_;
    vk::Handle<VkSampler> linear_clamp_;
    vk::Handle<VkSampler> nearest_clamp_;
    vk::Handle<VkSampler> ibl_sampler_;
    std::unique_ptr<EnvironmentLighting> lighting_;
    vk::Cubemap standin_cube_;
    vk::Image standin_lut_;
};

// Mean radiance of an environment map (lat-long or cube) over the sphere, solid-angle weighted.
glm::vec3 mean_radiance(const HdrImage& map);

}  // namespace parallax
