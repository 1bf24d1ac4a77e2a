#pragma once
// Fixed foveated rendering by an inset (docs/rendering.md, "Foveated rendering"): where
// each eye's full-resolution inset lies, the sub-frustum it renders, and the uniform block
// the inset's forward pass reads (the frame's, with the inset's eyes).
#include <array>
#include <cstdint>

#include <glm/glm.hpp>

#include "render/frame_uniforms.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/lens_mesh.hpp"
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

// The inverse of uv_from_field: the field's uv from the inset's, uv_field = uv_inset · xy +
// zw. Where the inset's passes read what the periphery's computed for the whole field.
glm::vec4 field_from_inset(const InsetRegion& region);

// Which of lens_mesh.frag's variants (kRegion) a lens-mesh triangle of a foveated frame
// needs: every point of it samples only the periphery's image (the inset's weight 0), only
// the inset's (weight 1), or the blend band in between (both images).
enum class LensRegion : uint8_t { Periphery = 0, Band = 1, Inset = 2 };
constexpr size_t kLensRegions = 3;

// The largest timewarp rotation (radians) for which lens_triangle_regions() stays true: a
// triangle is Periphery or Inset only if it stays so for every rotation up to this. A
// frame warped further draws every triangle with the blend (LensMeshPass::draw).
constexpr double kLensRegionWarpTolerance = 0.035;  // 2°

// Per emitted triangle of `mesh` (the order of mesh.indices), its region for the eyes'
// insets (InsetRegion::uv_from_field) and the seam's `blend`. A triangle's directions are
// linear across it (noperspective), so on the image plane it is the triangle of its
// vertices' points: bounded by their box over the three channels, widened by what a
// rotation up to kLensRegionWarpTolerance moves them (≤ θ·(1 + |s|²) per axis, to first
// order, at tangent position s; a factor 1.5 covers the rest).
std::vector<LensRegion> lens_triangle_regions(const HmdProfile& hmd, const LensMesh& mesh,
                                              const std::array<glm::vec4, 2>& uv_from_field, float blend);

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
