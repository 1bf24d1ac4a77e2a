#pragma once
// Fixed foveated rendering by an inset (docs/rendering.md, "Foveated rendering"): where
// each eye's full-resolution inset lies, the sub-frustum it renders, and the uniform block
// the inset's forward pass reads (the frame's, with the inset's eyes).
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "render/frame_uniforms.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/scene/foveation.hpp"
#include "render/stereo_views.hpp"
#include "render/vk/buffer.hpp"

namespace parallax {

// One eye's inset: a rectangle of the full-resolution eye image, whole pixels, so that the
// inset's pixel k is the full render's pixel x + k (the centre then equals the
// full-resolution frame). Centred on the lens axis (tangent 0, where the lens shows the most
// panel pixels per render pixel, render/lens_density.hpp), moved inside the field if needed.
struct InsetRegion {
    uint32_t x = 0, y = 0;           // top-left, in full-resolution render pixels
    uint32_t width = 0, height = 0;  // round(inset × eye resolution), at least 1
    EyeFov fov;                      // the off-axis sub-frustum of the eye's field it covers
    // The inset's uv from the full field's uv: uv_inset = uv · xy + zw (lens_mesh.frag).
    glm::vec4 uv_from_field{1.0f, 1.0f, 0.0f, 0.0f};
};

InsetRegion inset_region(const HmdProfile& hmd, int eye, float inset);

// The inset's eye views: the eyes' poses with their inset's projection.
std::array<EyeView, 2> inset_views(const std::array<EyeView, 2>& eyes, const std::array<InsetRegion, 2>& regions,
                                   float near = kNearPlane);

// A second frame uniform block for the inset's forward pass: the frame's (lights, shadows,
// environment) with the inset's eyes. Host-visible, rewritten each frame.
class InsetUniforms {
public:
    explicit InsetUniforms(vk::VulkanContext& ctx);
    void update(const FrameUniforms& frame, const std::array<EyeView, 2>& inset_eyes);
    VkBuffer buffer() const { return buffer_.get(); }
    uint64_t uploaded_bytes() const { return uploaded_bytes_; }

private:
    vk::Buffer buffer_;
    uint64_t uploaded_bytes_ = 0;
};

}  // namespace parallax
