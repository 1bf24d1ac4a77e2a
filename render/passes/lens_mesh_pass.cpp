#include "render/passes/lens_mesh_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <stdexcept>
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

bool one_fetch(const HmdProfile& hmd) {
    return hmd.distortion.chroma[0] == hmd.distortion.chroma[1] && hmd.distortion.chroma[1] == hmd.distortion.chroma[2];
}

FullscreenConfig lens_mesh_config(const HmdProfile& hmd, std::string input, const std::optional<LensMeshInset>& inset,
                                  VkImageView standin) {
    return FullscreenConfig{{FullscreenInput{std::move(input)},
                             FullscreenInput{inset ? inset->image : "display_color_inset", standin}},
                            sizeof(LensMeshPush),
                            {one_fetch(hmd) ? 1u : 0u, uint32_t(inset ? LensRegion::Band : LensRegion::Periphery)},
                            lens_mesh_vert_spv};
}

// The angle of the frame's timewarp rotation (both eyes share it).
double timewarp_angle(const FrameUniforms& frame) {
    const glm::mat4& m = frame.timewarp[0];
    return std::acos(std::clamp((double(m[0][0]) + m[1][1] + m[2][2] - 1.0) * 0.5, -1.0, 1.0));
}

}  // namespace

LensMeshPass::LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                           std::string input, std::optional<LensMeshInset> inset)
    : LensMeshPass(ctx, frame, hmd, cells, std::move(input), std::move(inset), make_sampled_standin(ctx, 2)) {}

LensMeshPass::LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                           std::string input, std::optional<LensMeshInset> inset, vk::Image standin)
    : FullscreenPass(ctx, frame, lens_mesh_frag_spv, lens_mesh_config(hmd, std::move(input), inset, standin.view())),
      inset_standin_(std::move(standin)),
      inset_(std::move(inset)),
      cells_(cells),
      ctx_(ctx),
      hmd_(hmd),
      frame_(frame) {
    // The pass's own pipeline is the blend (foveated) or the periphery-only shader (not); a
    // split pass adds the other two regions' variants.
    if (inset_ && inset_->split) {
        const uint32_t fetch = one_fetch(hmd) ? 1u : 0u;
        periphery_variant_ = add_variant({fetch, uint32_t(LensRegion::Periphery)});
        inset_variant_ = add_variant({fetch, uint32_t(LensRegion::Inset)});
    }
    upload_mesh();
}

void LensMeshPass::set_inset_map(const std::array<glm::vec4, 2>& uv_from_field) {
    if (!inset_) throw std::logic_error("set_inset_map: the lens mesh is not foveated");
    inset_->uv_from_field = uv_from_field;
    upload_mesh();
}

void LensMeshPass::set_inset_image(std::string image) {
    if (!inset_) throw std::logic_error("set_inset_image: the lens mesh is not foveated");
    inset_->image = image;
    set_input(1, std::move(image));  // lens_mesh_config: the inset is input 1
}

// The mesh's triangles grouped by region (one region, Band or Periphery, unless split), each
// region eye 0's then eye 1's, in the mesh's order within.
void LensMeshPass::upload_mesh() {
    const LensMesh mesh = build_lens_mesh(hmd_, cells_);
    triangles_ = static_cast<uint32_t>(mesh.indices.size() / 3);
    std::vector<LensRegion> regions;
    if (inset_ && inset_->split) {
        regions = lens_triangle_regions(hmd_, mesh, inset_->uv_from_field, inset_->blend);
    } else {
        regions.assign(triangles_, inset_ ? LensRegion::Band : LensRegion::Periphery);
    }
    std::vector<uint32_t> indices;
    indices.reserve(mesh.indices.size());
    for (size_t r = 0; r < kLensRegions; ++r)
        for (int eye = 0; eye < 2; ++eye) {
            first_index_[r][eye] = uint32_t(indices.size());
            const LensMeshEye& range = mesh.eyes[eye];
            for (uint32_t i = range.first_index; i < range.first_index + range.index_count; i += 3)
                if (size_t(regions[i / 3]) == r) indices.insert(indices.end(), &mesh.indices[i], &mesh.indices[i] + 3);
            index_count_[r][eye] = uint32_t(indices.size()) - first_index_[r][eye];
        }
    vertices_ = vk::upload_buffer(ctx_, mesh.vertices.data(), mesh.vertices.size() * sizeof(LensMeshVertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    // A lens that hides the whole image leaves no triangle; keep a valid (unused) buffer.
    const uint32_t none = 0;
    indices_ = indices.empty() ? vk::upload_buffer(ctx_, &none, sizeof(none), VK_BUFFER_USAGE_INDEX_BUFFER_BIT)
                               : vk::upload_buffer(ctx_, indices.data(), indices.size() * sizeof(uint32_t),
                                                   VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
}

std::array<uint32_t, kLensRegions> LensMeshPass::region_triangles() const {
    std::array<uint32_t, kLensRegions> out{};
    for (size_t r = 0; r < kLensRegions; ++r) out[r] = (index_count_[r][0] + index_count_[r][1]) / 3;
    return out;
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
}

// One region's triangles, per eye: in multiview both draws run in both views (each view
// collapses the other eye's triangles). One multiview draw over a region's both eyes (the
// ranges are adjacent) is enough in principle, but lavapipe then draws a block of eye 0's
// triangles wrongly when the range does not start at index 0 (FoveationRender's multiview
// centre test fails by 131/255); per eye it is right.
void LensMeshPass::draw_region(const PassContext& ctx, size_t region) {
    const auto& first = first_index_[region];
    const auto& count = index_count_[region];
    if (multiview()) {
        for (int eye = 0; eye < 2; ++eye)
            if (count[eye] > 0) vkCmdDrawIndexed(ctx.cmd, count[eye], 1, first[eye], 0, 0);
    } else {
        const uint32_t eye = ctx.eye_base;
        if (count[eye] > 0) vkCmdDrawIndexed(ctx.cmd, count[eye], 1, first[eye], 0, 0);
    }
}

void LensMeshPass::draw(const PassContext& ctx) {
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = vertices_.get();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, indices_.get(), 0, VK_INDEX_TYPE_UINT32);
    // The pass's own pipeline (bound) draws every region when not split, or when the
    // timewarp turns further than the regions were classified for: the blend is right anywhere.
    const bool split = inset_ && inset_->split && timewarp_angle(frame_.data()) <= kLensRegionWarpTolerance;
    if (!split) {
        for (size_t r = 0; r < kLensRegions; ++r) draw_region(ctx, r);
        return;
    }
    draw_region(ctx, size_t(LensRegion::Band));
    bind_variant(ctx.cmd, periphery_variant_);
    draw_region(ctx, size_t(LensRegion::Periphery));
    bind_variant(ctx.cmd, inset_variant_);
    draw_region(ctx, size_t(LensRegion::Inset));
}

}  // namespace parallax
