#include "render/passes/distortion_pass.hpp"

#include <utility>

#include "shaders/distortion.frag.spv.h"
#include "shaders/distortion.vert.spv.h"

namespace parallax {

DistortionPass::DistortionPass(vk::VulkanContext& ctx, const FrameResources& frame, bool distort, std::string input)
    : FullscreenPass(ctx, frame, std::move(input), distortion_frag_spv, distortion_vert_spv), distort_(distort) {}

PassIO panel_pass_io(const std::string& input) {
    PassIO io;
    io.sampled = {input};
    io.color.push_back({"panel", {kPanelFormat, SizeClass::Panel, 2}, std::array<float, 4>{0, 0, 0, 1}});
    io.extent = SizeClass::Panel;
    io.late = true;
    return io;
}

PassIO DistortionPass::declare() const { return panel_pass_io(input()); }

}  // namespace parallax
