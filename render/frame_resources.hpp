#pragma once
// What every pass of a frame shares: the per-frame uniform buffer and the environment
// map (a 1×1 stand-in when the scene has none, so layouts never change with the scene).
#include <array>

#include "render/frame_uniforms.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/scene/scene.hpp"
#include "render/stereo_views.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax {

class FrameResources {
public:
    FrameResources(vk::VulkanContext& ctx, const Scene& scene);

    // Writes the uniform block for this frame's eyes (host-visible, read at submit).
    void update(const std::array<EyeView, 2>& eyes, const HmdProfile& hmd, bool distortion, float uv_scale_x,
                float uv_scale_y);
    // Rotation-only timewarp from the rendered head orientation to the displayed one.
    void set_timewarp(const glm::dquat& rendered, const glm::dquat& displayed);

    VkBuffer uniforms() const { return uniforms_.get(); }
    VkImageView environment_view() const { return environment_.view(); }
    VkSampler environment_sampler() const { return environment_sampler_; }
    VkSampler linear_clamp_sampler() const { return linear_clamp_; }
    const FrameUniforms& data() const { return data_; }

private:
    void set_environment(const Scene& scene);
    void set_lights(const Scene& scene);

    FrameUniforms data_{};
    vk::Buffer uniforms_;
    vk::Image environment_;
    vk::Handle<VkSampler> environment_sampler_;
    vk::Handle<VkSampler> linear_clamp_;
};

// Mean radiance of an equirectangular map over the sphere (solid-angle weighted).
glm::vec3 mean_radiance(const HdrImage& map);

}  // namespace parallax
