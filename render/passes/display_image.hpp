#pragma once
// The display image: each eye's finished, sRGB-encoded picture at render resolution, which
// the panel pass (lens mesh or per-pixel distortion) resamples onto the panel. The
// composite writes it (shaders/composite.frag), or the forward pass itself when nothing
// lies between the two (ForwardPass::set_display_output). 8 bits: an 8-bit bilinear fetch
// is ~3× cheaper than a half-float one on lavapipe, and the panel pass does three per pixel.
#include <vulkan/vulkan.h>

namespace parallax {

constexpr VkFormat kDisplayColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr const char* kDisplayColorImage = "display_color";

}  // namespace parallax
