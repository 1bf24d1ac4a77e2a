#include "render/passes/shadow_casters.hpp"

#include <cstddef>

#include "shaders/shadow.frag.spv.h"
#include "shaders/shadow.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `ShadowDraw` in shaders/shadow.vert.
struct ShadowPushConstants {
    glm::mat4 model;
    uint32_t matrix;
    uint32_t pad[3];
};
static_assert(sizeof(ShadowPushConstants) == 80);

}  // namespace

ShadowCasters::ShadowCasters(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu,
                             const FrameResources& frame)
    : ctx_(ctx), scene_(scene), gpu_(gpu), frame_set_(ctx.device(), frame) {
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const Primitive& prim = scene.primitives[scene.instances[i].primitive];
        const bool blended = prim.material >= 0 && scene.materials[prim.material].alpha_mode == AlphaMode::Blend;
        if (!blended) casters_.push_back(int(i));
    }
    VkDevice device = ctx.device();
    const VkDescriptorSetLayout sets[] = {frame_set_.layout};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(ShadowPushConstants));
}

void ShadowCasters::prepare(VkFormat depth_format) {
    if (pipeline_) return;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = shadow_vert_spv;
    desc.fragment_spirv = shadow_frag_spv;
    desc.layout = layout_;
    desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
    desc.depth_format = depth_format;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;  // standard depth: near = 0
    desc.view_mask = 0;
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void ShadowCasters::record(VkCommandBuffer cmd, uint32_t matrix) const {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_.set, 0, nullptr);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    // No face culling: closed and open meshes alike cast, whatever the winding.
    vkCmdSetCullMode(cmd, VK_CULL_MODE_NONE);
    if (casters_.empty()) return;
    VkDeviceSize offset = 0;
    VkBuffer vertices = gpu_.vertices();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, gpu_.indices(), 0, VK_INDEX_TYPE_UINT32);
    for (int index : casters_) {
        const Instance& inst = scene_.instances[index];
        const Primitive& prim = scene_.primitives[inst.primitive];
        ShadowPushConstants pc{};
        pc.model = inst.world;
        pc.matrix = matrix;
        vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc),
                           &pc);
        vkCmdDrawIndexed(cmd, prim.index_count, 1, prim.first_index, prim.vertex_offset, 0);
    }
}

}  // namespace parallax
