#include "render/passes/display_encode_pass.hpp"

#include "shaders/display_encode.frag.spv.h"

namespace parallax {

DisplayEncodePass::DisplayEncodePass(vk::VulkanContext& ctx, const FrameResources& frame)
    : FullscreenPass(ctx, frame, "hdr_color", display_encode_frag_spv) {}

PassIO DisplayEncodePass::declare() const {
    PassIO io;
    io.sampled = {input()};
    io.color.push_back({"display_color", {kDisplayColorFormat, SizeClass::Render, 2}, std::array<float, 4>{0, 0, 0, 1}});
    return io;
}

}  // namespace parallax
