#include "render/passes/lens_mesh_pass.hpp"

#include <cstddef>
#include <cstring>
#include <utility>

#include "render/lens_mesh.hpp"
#include "render/passes/composite_pass.hpp"
#include "render/passes/distortion_pass.hpp"
#include "shaders/lens_mesh.frag.spv.h"
#include "shaders/lens_mesh.vert.spv.h"

namespace parallax {

namespace {

// Mirrors `Draw` in shaders/lens_mesh.vert.
struct LensMeshPush {
    uint32_t eye_base;
    float blend;
    uint32_t pad[2];
    glm::vec4 inset_map[2];
};

}  // namespace

LensMeshPass::LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                           std::string input, std::optional<LensMeshInset> inset)
    : LensMeshPass(ctx, frame, hmd, cells, std::move(input), std::move(inset), make_sampled_standin(ctx, 2)) {}

LensMeshPass::LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                           std::string input, std::optional<LensMeshInset> inset, vk::Image standin)
    : FullscreenPass(ctx, frame, lens_mesh_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)},
                                       FullscreenInput{inset ? inset->image : "display_color_inset", standin.view()}},
                                      sizeof(LensMeshPush),
                                      {},
                                      lens_mesh_vert_spv}),
      inset_standin_(std::move(standin)),
      inset_(std::move(inset)),
      cells_(cells),
      one_fetch_(hmd.distortion.chroma[0] == hmd.distortion.chroma[1] &&
                 hmd.distortion.chroma[1] == hmd.distortion.chroma[2]) {
    const LensMesh mesh = build_lens_mesh(hmd, cells);
    triangles_ = static_cast<uint32_t>(mesh.indices.size() / 3);
    for (int eye = 0; eye < 2; ++eye) {
        first_index_[eye] = mesh.eyes[eye].first_index;
        index_count_[eye] = mesh.eyes[eye].index_count;
    }
    vertices_ = vk::upload_buffer(ctx, mesh.vertices.data(), mesh.vertices.size() * sizeof(LensMeshVertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    // A lens that hides the whole image leaves no triangle; keep a valid (unused) buffer.
    const uint32_t none = 0;
    indices_ = mesh.indices.empty()
                   ? vk::upload_buffer(ctx, &none, sizeof(none), VK_BUFFER_USAGE_INDEX_BUFFER_BIT)
                   : vk::upload_buffer(ctx, mesh.indices.data(), mesh.indices.size() * sizeof(uint32_t),
                                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

PassIO LensMeshPass::declare() const {
    PassIO io = panel_pass_io(input());
    if (inset_) io.sampled.push_back(inset_->image);
    return io;
}

std::vector<uint8_t> LensMeshPass::push_constants(const PassContext& ctx) const {
    LensMeshPush push{ctx.eye_base, inset_ ? inset_->blend : 0.0f, {0, 0}, {glm::vec4(0.0f), glm::vec4(0.0f)}};
    if (inset_)
        for (size_t e = 0; e < 2; ++e) push.inset_map[e] = inset_->uv_from_field[e];
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

void LensMeshPass::describe(vk::GraphicsPipelineDesc& desc) const {
    desc.vertex_bindings = {{0, sizeof(LensMeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {
        {0, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(LensMeshVertex, panel)},
        {1, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(LensMeshVertex, tangent)},
        {2, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(LensMeshVertex, depth)},
        {3, 0, VK_FORMAT_R32_SFLOAT, offsetof(LensMeshVertex, eye)},
    };
    desc.specialization = {one_fetch_ ? 1u : 0u, inset_ ? 1u : 0u};
}

void LensMeshPass::draw(const PassContext& ctx) {
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = vertices_.get();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, indices_.get(), 0, VK_INDEX_TYPE_UINT32);
    if (multiview()) {
        // One draw for both views: each view collapses the other eye's triangles.
        vkCmdDrawIndexed(ctx.cmd, index_count_[0] + index_count_[1], 1, 0, 0, 0);
    } else {
        const uint32_t eye = ctx.eye_base;
        if (index_count_[eye] > 0) vkCmdDrawIndexed(ctx.cmd, index_count_[eye], 1, first_index_[eye], 0, 0);
    }
}

}  // namespace parallax
