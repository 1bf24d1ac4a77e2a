#include "render/passes/shafts_pass.hpp"

#include <cstring>

#include "render/passes/block_sum_pass.hpp"
#include "render/passes/composite_pass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/shadow_pass.hpp"
#include "shaders/shafts.frag.spv.h"
#include "shaders/shafts_apply.frag.spv.h"
#include "shaders/shafts_apply.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/shafts.frag.
struct ShaftsPush {
    uint32_t eye_base;
    float sigma_t;
    float far_m;
    uint32_t pad;
    uint32_t render_extent[2];
};

// Mirrors `Params` in shaders/shafts_apply.frag.
struct ShaftsApplyPush {
    uint32_t eye_base;
    float sigma_t;
    float sigma_s;
    float g;
    float far_m;
    float same_fraction;
    uint32_t light;
    uint32_t pad;
    uint32_t render_extent[2];
    uint32_t extent[2];
    uint32_t inset_extent[2];       // the inset's viewport (the inset pass only)
    uint32_t pad2[2];
    glm::vec4 field_from_inset[2];  // ShaftsApplyInset (the inset pass only)
};

}  // namespace

std::optional<size_t> shafts_sun(const Scene& scene) {
    if (const auto shadowed = shadowed_light(scene)) return shadowed;
    for (size_t i = 0; i < scene.lights.size() && i < kMaxLights; ++i)
        if (scene.lights[i].type == Light::Type::Directional) return i;
    return std::nullopt;
}

bool shafts_block_sum(const ShaftsEffect& shafts) {
    return shafts.pattern == ShaftsPattern::Interleaved && shafts.block > 1;
}

ShaftsPass::ShaftsPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene, const Medium& medium,
                       const ShaftsEffect& shafts, std::string output)
    : ShaftsPass(ctx, frame, scene, medium, shafts, std::move(output), make_sampled_standin(ctx, 2)) {}


ShaftsPass::ShaftsPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene, const Medium& medium,
                       const ShaftsEffect& shafts, std::string output, vk::Image standin)
    : FullscreenPass(ctx, frame, shafts_frag_spv,
                     FullscreenConfig{{FullscreenInput{"depth", VK_NULL_HANDLE, true},
                                       FullscreenInput{kShadowMapImage, standin.view(), true}},
                                      sizeof(ShaftsPush),
                                      {uint32_t(shafts.samples), uint32_t(shafts.block), pattern_constant(shafts.pattern),
                                       uint32_t(shafts.divisor)},
                                      {}}),
      shadow_standin_(std::move(standin)),
      medium_(medium),
      shafts_(shafts),
      cascades_(shadowed_light(scene).has_value()),
      output_(std::move(output)) {}

PassIO ShaftsPass::declare() const {
    PassIO io;
    io.sampled = {"depth"};
    if (cascades_) io.sampled.push_back(kShadowMapImage);
    GraphImageDesc desc{kShaftsLightFormat, SizeClass::Render, 2};
    desc.divisor = uint32_t(shafts_.divisor);
    io.color.push_back({output_, desc, std::nullopt});  // every rendered texel is written
    return io;
}

std::vector<uint8_t> ShaftsPass::push_constants(const PassContext& ctx) const {
    return push_bytes(ShaftsPush{ctx.eye_base, medium_.sigma_t, medium_.far_m, 0u, {ctx.render.width, ctx.render.height}});
}

ShaftsApplyPass::ShaftsApplyPass(vk::VulkanContext& ctx, const FrameResources& frame, const Scene& scene,
                                 std::string target, const Medium& medium, const ShaftsEffect& shafts,
                                 std::optional<ShaftsApplyInset> inset)
    : FullscreenPass(ctx, frame, shafts_apply_frag_spv,
                     FullscreenConfig{{FullscreenInput{inset ? inset->depth : "depth", VK_NULL_HANDLE, true},
                                       FullscreenInput{kShaftsLightImage, VK_NULL_HANDLE, true}},
                                      sizeof(ShaftsApplyPush),
                                      {uint32_t(shafts.divisor), inset ? 1u : 0u},
                                      shafts_apply_vert_spv}),
      target_(std::move(target)),
      medium_(medium),
      shafts_(shafts),
      sun_(shafts_sun(scene)),
      inset_(std::move(inset)) {}

// Draws onto the target (loaded, not cleared), which every later pass then reads with the
// shafts in it: the graph orders this pass after the target's earlier writer.
PassIO ShaftsApplyPass::declare() const {
    PassIO io;
    io.sampled = {inset_ ? inset_->depth : std::string("depth"), kShaftsLightImage};
    const GraphImageDesc desc = inset_ ? GraphImageDesc{kHdrColorFormat, SizeClass::Render, 2, inset_->extent}
                                       : GraphImageDesc{kHdrColorFormat, SizeClass::Render, 2};
    io.color.push_back({target_, desc, std::nullopt});
    return io;
}

void ShaftsApplyPass::describe(vk::GraphicsPipelineDesc& desc) const { desc.extinction_blend = true; }

void ShaftsApplyPass::set_inset(VkExtent2D extent, const std::array<glm::vec4, 2>& field_from_inset) {
    if (!inset_) return;
    inset_->extent = extent;
    inset_->field_from_inset = field_from_inset;
}

std::vector<uint8_t> ShaftsApplyPass::push_constants(const PassContext& ctx) const {
    const VkExtent2D lit = fraction_of(ctx.render, uint32_t(shafts_.divisor));
    // Without a directional light nothing scatters into the ray: σ_s = 0 (light 0 is then never read).
    const float sigma_s = sun_ ? medium_.sigma_s : 0.0f;
    ShaftsApplyPush push{ctx.eye_base, medium_.sigma_t, sigma_s, medium_.g, medium_.far_m,
                         kBlockSumSameSurface, uint32_t(sun_.value_or(0)), 0u,
                         {ctx.render.width, ctx.render.height}, {lit.width, lit.height},
                         {ctx.extent.width, ctx.extent.height}, {0u, 0u}, {glm::vec4(0.0f), glm::vec4(0.0f)}};
    if (inset_) {
        push.field_from_inset[0] = inset_->field_from_inset[0];
        push.field_from_inset[1] = inset_->field_from_inset[1];
    }
    return push_bytes(push);
}

}  // namespace parallax
