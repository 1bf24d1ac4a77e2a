#include "render/passes/composite_pass.hpp"

#include "shaders/composite.frag.spv.h"
#include "shaders/composite.vert.spv.h"

namespace parallax {
namespace {

struct CompositePush {
    uint32_t eye_base;
    float key;
    float white;
    uint32_t pad;
    uint32_t render_extent[2];
    uint32_t inset_extent[2];       // CompositeInsetField: the inset's viewport
    glm::vec4 field_from_inset[2];  // CompositeInsetField: uv_field = uv_inset · xy + zw, per eye
};

}  // namespace

vk::Image make_sampled_standin(vk::VulkanContext& ctx, uint32_t layers) {
    vk::Image image(ctx, vk::ImageInfo{VK_FORMAT_R32G32B32A32_SFLOAT, {1, 1}, layers, 1,
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    vk::clear_to_readable(ctx, image.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers},
                          VkClearColorValue{{1, 1, 0, 0}});
    return image;
}


CompositePass::CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                             const std::optional<TonemapEffect>& tonemap, VkFormat output_format,
                             CompositeGlare glare, CompositeTarget target)
    : CompositePass(ctx, frame, std::move(input), tonemap, output_format, glare, std::move(target),
                    make_sampled_standin(ctx),
                    make_sampled_standin(ctx, 2)) {}

CompositePass::CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                             const std::optional<TonemapEffect>& tonemap, VkFormat output_format,
                             CompositeGlare glare, CompositeTarget target, vk::Image standin,
                             vk::Image glare_standin)
    : FullscreenPass(ctx, frame, composite_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"exposure", standin.view()},
                                       FullscreenInput{"glare", glare_standin.view()},
                                       FullscreenInput{glare.camera_blur.empty() ? "camera_blur" : glare.camera_blur,
                                                       glare_standin.view()},
                                       FullscreenInput{"depth", glare_standin.view(), true},
                                       // binding 6: the inset's depth (CompositeInsetField::depth)
                                       FullscreenInput{target.field ? target.field->depth : std::string(),
                                                       glare_standin.view(), true}},
                                      sizeof(CompositePush),
                                      {tonemap ? 1u : 0u, glare.add ? 1u : 0u, glare.hdr_output ? 1u : 0u,
                                       glare.camera_blur.empty() ? 0u : 1u, target.field ? 1u : 0u},
                                      composite_vert_spv}),
      exposure_standin_(std::move(standin)),
      glare_standin_(std::move(glare_standin)),
      glare_(glare),
      target_(std::move(target)),
      tonemap_(tonemap),
      output_format_(output_format) {}

PassIO CompositePass::declare() const {
    PassIO io;
    if (bypassed_) return io;
    io.sampled = {input()};
    if (tonemap_) io.sampled.push_back("exposure");
    if (glare_.add) io.sampled.push_back("glare");
    if (!glare_.camera_blur.empty()) {
        io.sampled.push_back(glare_.camera_blur);
        io.sampled.push_back("depth");
        if (target_.field && !target_.field->depth.empty()) io.sampled.push_back(target_.field->depth);
    }
    io.color.push_back({target_.output, {output_format_, SizeClass::Render, 2, target_.fixed_extent},
                        std::array<float, 4>{0, 0, 0, 1}});
    if (glare_.hdr_output)
        io.color.push_back({kHdrEffectsImage, {VK_FORMAT_R16G16B16A16_SFLOAT, SizeClass::Render, 2},
                            std::array<float, 4>{0, 0, 0, 1}});
    return io;
}

std::vector<uint8_t> CompositePass::push_constants(const PassContext& ctx) const {
    CompositePush push{ctx.eye_base, tonemap_ ? tonemap_->key : 0.0f, tonemap_ ? tonemap_->white : 1.0f, 0,
                       {ctx.render.width, ctx.render.height}, {ctx.extent.width, ctx.extent.height},
                       {glm::vec4(0.0f), glm::vec4(0.0f)}};
    if (target_.field) {
        push.field_from_inset[0] = target_.field->field_from_inset[0];
        push.field_from_inset[1] = target_.field->field_from_inset[1];
    }
    return push_bytes(push);
}

}  // namespace parallax
