#include "render/passes/velocity_pass.hpp"

#include <cstddef>

#include "render/passes/forward_pass.hpp"
#include "shaders/velocity.frag.spv.h"
#include "shaders/velocity.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `VelocityDraw` in shaders/velocity.vert: 116 bytes, within the 128 every device
// offers (the previous transform is affine: its three rows suffice).
struct VelocityPushConstants {
    glm::mat4 model;
    glm::vec4 previous_rows[3];
    uint32_t eye_base;
};
static_assert(sizeof(VelocityPushConstants) <= 128);

}  // namespace

VelocityPass::VelocityPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu,
                           const FrameResources& frame, bool head_motion)
    : ctx_(ctx), scene_(scene), gpu_(gpu), head_motion_(head_motion), frame_set_(ctx.device(), frame) {
    VkDevice device = ctx.device();
    const VkDescriptorSetLayout sets[] = {frame_set_.layout};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(VelocityPushConstants));
}

PassIO VelocityPass::declare() const {
    PassIO io;
    io.color.push_back({kObjectVelocityImage, {kObjectVelocityFormat, SizeClass::Render, 2}, std::array<float, 4>{0, 0, 0, 0}});
    io.depth = DepthWrite{"velocity_depth", {kDepthFormat, SizeClass::Render, 2}, 0.0f};  // reverse-Z: far = 0
    return io;
}

void VelocityPass::prepare(const PassSetup& setup) {
    if (setup.view_mask == view_mask_ && setup.samples == samples_) return;
    view_mask_ = setup.view_mask;
    samples_ = setup.samples;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = velocity_vert_spv;
    desc.fragment_spirv = velocity_frag_spv;
    desc.layout = layout_;
    desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
    desc.color_formats = setup.color_formats;
    desc.depth_format = setup.depth_format;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.view_mask = setup.view_mask;
    desc.samples = setup.samples;  // the frame's MSAA count: the graph multisamples geometry passes
    desc.specialization = {head_motion_ ? 1u : 0u};
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void VelocityPass::record(const PassContext& ctx) {
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_.set, 0, nullptr);
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);  // every moving surface, whatever its winding
    if (moved_.empty()) return;
    VkDeviceSize offset = 0;
    VkBuffer vertices = gpu_.vertices();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, gpu_.indices(), 0, VK_INDEX_TYPE_UINT32);
    for (const MovedInstance& moved : moved_) {
        const Instance& inst = scene_.instances[moved.instance];
        const Primitive& prim = scene_.primitives[inst.primitive];
        VelocityPushConstants pc{};
        pc.model = inst.world;
        const glm::mat4 rows = glm::transpose(moved.previous_world);
        for (int r = 0; r < 3; ++r) pc.previous_rows[r] = rows[r];
        pc.eye_base = ctx.eye_base;
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
        vkCmdDrawIndexed(ctx.cmd, prim.index_count, 1, prim.first_index, prim.vertex_offset, 0);
    }
}

}  // namespace parallax
