#pragma once
// A descriptor set holding only the frame's uniform block (binding 0), for the geometry
// passes that read nothing else (shadow casters, velocity): its layout, its pool and the set.
#include "render/frame_resources.hpp"
#include "render/frame_uniforms.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax {

struct FrameUniformSet {
    vk::Handle<VkDescriptorSetLayout> layout;
    vk::Handle<VkDescriptorPool> pool;
    VkDescriptorSet set = VK_NULL_HANDLE;

    FrameUniformSet(VkDevice device, const FrameResources& frame) {
        const vk::DescriptorBinding bindings[] = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}};
        layout = vk::make_set_layout(device, bindings);
        pool = vk::make_descriptor_pool(device, bindings, 1);
        set = vk::allocate_set(device, pool, layout);
        vk::write_buffer_descriptor(device, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.uniforms(),
                                    sizeof(FrameUniforms));
    }
};

}  // namespace parallax
