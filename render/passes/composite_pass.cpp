#include "render/passes/composite_pass.hpp"

#include <cstring>

#include "shaders/composite.frag.spv.h"

namespace parallax {
namespace {

struct CompositePush {
    uint32_t eye_base;
    float key;
    float white;
};

vk::Image make_standin(vk::VulkanContext& ctx) {
    vk::Image image(ctx, vk::ImageInfo{VK_FORMAT_R32G32B32A32_SFLOAT, {1, 1}, 1, 1,
                                       VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    vk::clear_to_readable(ctx, image.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}, VkClearColorValue{{1, 1, 0, 0}});
    return image;
}

}  // namespace

CompositePass::CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                             const std::optional<TonemapEffect>& tonemap, VkFormat output_format)
    : CompositePass(ctx, frame, std::move(input), tonemap, output_format, make_standin(ctx)) {}

CompositePass::CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                             const std::optional<TonemapEffect>& tonemap, VkFormat output_format, vk::Image standin)
    : FullscreenPass(ctx, frame, composite_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"exposure", standin.view()}},
                                      sizeof(CompositePush),
                                      {tonemap ? 1u : 0u},
                                      {}}),
      exposure_standin_(std::move(standin)),
      tonemap_(tonemap),
      output_format_(output_format) {}

PassIO CompositePass::declare() const {
    PassIO io;
    io.sampled = {input()};
    if (tonemap_) io.sampled.push_back("exposure");
    io.color.push_back({"display_color", {output_format_, SizeClass::Render, 2}, std::array<float, 4>{0, 0, 0, 1}});
    return io;
}

std::vector<uint8_t> CompositePass::push_constants(const PassContext& ctx) const {
    const CompositePush push{ctx.eye_base, tonemap_ ? tonemap_->key : 0.0f, tonemap_ ? tonemap_->white : 1.0f};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
