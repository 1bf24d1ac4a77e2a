#pragma once
// Depth of field (section 4.3 of the algorithms digest; docs/rendering.md, "Depth of
// field and motion blur"): one half-size pass (¼ of the pixels) per eye after `forward`,
// merged into the full-size image by the composite (shaders/camera_blur.glsl).
//   dof  hdr_color + depth -> hdr_dof (½ × ½; alpha: the blur radius in render pixels) :
//        thin-lens gather, see shaders/dof.frag
// The blur radius is the digest's r = |Z − P'|·S in the eye's tangent plane (degrees of
// visual angle, never pixels); both eyes use one focus distance (the scene's, or the
// vergence distance of the eyes' centre rays).
#include <array>

#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"
#include "render/stereo_views.hpp"

namespace parallax {

constexpr const char* kDofImage = "hdr_dof";
// The camera effects' images (hdr_dof, hdr_motion) are this fraction of the render size per axis.
constexpr uint32_t kCameraBlurDivisor = 2;
// The focus distances the scene file allows (docs/formats.md): 1 cm … 10 km.
constexpr float kMinFocusM = 0.01f;
constexpr float kMaxFocusM = 1e4f;
// A sample is rejected when its screen depth differs from the centre's by more than this
// fraction of the larger (the digest's "depth differs strongly"; shaders/dof.frag).
constexpr float kDofRejectFraction = 0.2f;

// "focus_m": "auto": where the two eyes' centre rays (the image centres) pass closest,
// as view depth of the eyes; rays that do not converge in front (parallel or diverging,
// as with canted displays) focus at kMaxFocusM. Always within [kMinFocusM, kMaxFocusM].
float vergence_distance(const std::array<EyeView, 2>& eyes);

class DofPass final : public FullscreenPass {
public:
    DofPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, const DofEffect& dof);

    std::string name() const override { return "dof"; }
    PassIO declare() const override;
    // This frame's focus: the scene's, or for "auto" the vergence of these eyes.
    void set_eyes(const std::array<EyeView, 2>& eyes);
    float focus_distance() const { return focus_m_; }

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    DofEffect dof_;
    float focus_m_;
};

}  // namespace parallax
