#include "render/passes/ao_depth_pass.hpp"

#include <cstddef>

#include "render/passes/forward_pass.hpp"
#include "shaders/ao_depth.frag.spv.h"
#include "shaders/ao_depth.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `AoDepthDraw` in shaders/ao_depth.vert.
struct AoDepthPushConstants {
    glm::mat4 model;
    uint32_t eye_base;
    uint32_t pad[3];
};
static_assert(sizeof(AoDepthPushConstants) == 80);

}  // namespace

AoDepthPass::AoDepthPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame)
    : ctx_(ctx), scene_(scene), gpu_(gpu), frame_set_(ctx.device(), frame) {
    const VkDescriptorSetLayout sets[] = {frame_set_.layout};
    layout_ = vk::make_pipeline_layout(ctx.device(), sets, sizeof(AoDepthPushConstants));
}

PassIO AoDepthPass::declare() const {
    PassIO io;
    io.depth = DepthWrite{kAoDepthImage, {kDepthFormat, SizeClass::Render, 2}, 0.0f};  // reverse-Z: far = 0
    return io;
}

void AoDepthPass::prepare(const PassSetup& setup) {
    if (pipeline_ && setup.view_mask == view_mask_ && setup.samples == samples_) return;
    view_mask_ = setup.view_mask;
    samples_ = setup.samples;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = ao_depth_vert_spv;
    desc.fragment_spirv = ao_depth_frag_spv;
    desc.layout = layout_;
    desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
    desc.depth_format = setup.depth_format;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_GREATER;  // reverse-Z, as forward
    desc.view_mask = setup.view_mask;
    desc.samples = setup.samples;
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void AoDepthPass::record(const PassContext& ctx) {
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_.set, 0, nullptr);
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    if (opaque_.empty()) return;
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = gpu_.vertices();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, gpu_.indices(), 0, VK_INDEX_TYPE_UINT32);
    for (const DrawItem& item : opaque_) {
        const Instance& inst = scene_.instances[item.instance];
        const Primitive& prim = scene_.primitives[inst.primitive];
        AoDepthPushConstants pc{};
        pc.model = inst.world;
        pc.eye_base = ctx.eye_base;
        vkCmdSetCullMode(ctx.cmd, item.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc),
                           &pc);
        vkCmdDrawIndexed(ctx.cmd, prim.index_count, 1, prim.first_index, prim.vertex_offset, 0);
    }
}

}  // namespace parallax
