#pragma once
// The HDR chain's one full-resolution pass (docs/rendering.md, "HDR chain"): tone mapping
// with the adapted luminance when the scene asks for it, then the display encoding into
// the 8-bit sRGB eye images the panel pass resamples. Without tone mapping it is the
// clamp-and-encode of the HDR values. See shaders/composite.frag.
#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "render/passes/display_image.hpp"
#include "render/passes/fullscreen_pass.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

// The linear image tone mapping reads, after the HDR effects (`--hdr` with bloom or flare).
constexpr const char* kHdrEffectsImage = "hdr_effects";

// A 1×1 RGBA32F image of (1, 1, 0, 0) in every layer, shader-readable: bound for an
// optional input whose effect is off.
vk::Image make_sampled_standin(vk::VulkanContext& ctx, uint32_t layers = 1);

struct CompositeGlare {
    bool add = false;         // add the ¼-size "glare" image (bloom, flare) before tone mapping
    bool hdr_output = false;  // also write kHdrEffectsImage (RGBA16F)
    // The half-size image of depth of field / motion blur to merge first (shaders/camera_blur.glsl); empty: none.
    std::string camera_blur;
};

// A foveated frame's inset composite reads the periphery's effects (the glare, the camera
// blurs) where its pixels lie in the field: per eye the inverse of the inset's uv map
// (field_from_inset, render/foveation.hpp); with a camera blur also the inset's own depth,
// for the merge's depth test (docs/rendering.md, "Foveated rendering", "Glare on the
// inset", "Depth of field and motion blur on the inset").
struct CompositeInsetField {
    std::array<glm::vec4, 2> field_from_inset{};  // uv_field = uv_inset · xy + zw, per eye
    std::string depth;                            // the inset's depth image (with a camera blur)
};

// Where the composite writes: the eye images (the default), or a foveated frame's inset
// (its own display image at the inset's fixed size).
struct CompositeTarget {
    std::string pass = "composite";
    std::string output = kDisplayColorImage;
    std::optional<VkExtent2D> fixed_extent;    // nullopt: the render size
    std::optional<CompositeInsetField> field;  // the inset's: set with fixed_extent
};

class CompositePass final : public FullscreenPass {
public:
    // `output_format`: the display image's; tests read the encoded values in float.
    CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                  const std::optional<TonemapEffect>& tonemap, VkFormat output_format = kDisplayColorFormat,
                  CompositeGlare glare = {}, CompositeTarget target = {});

    std::string name() const override { return target_.pass; }
    // The forward pass writes the display image itself (StereoRenderer::writes_display_directly):
    // from the next compile the composite declares nothing, so the graph drops it.
    void set_bypassed(bool on) { bypassed_ = on; }
    // A fixed-size target's new size, from the next compile (a foveated frame's inset).
    void set_fixed_extent(VkExtent2D extent) { target_.fixed_extent = extent; }
    // The inset's new place in the field (with set_fixed_extent, when the inset resizes).
    void set_field_from_inset(const std::array<glm::vec4, 2>& maps) {
        if (target_.field) target_.field->field_from_inset = maps;
    }
    PassIO declare() const override;

private:
    CompositePass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                  const std::optional<TonemapEffect>& tonemap, VkFormat output_format, CompositeGlare glare,
                  CompositeTarget target, vk::Image standin, vk::Image glare_standin);
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;

    vk::Image exposure_standin_;  // bound when there is no tone mapping (never read then)
    vk::Image glare_standin_;     // bound when there is no glare (never read then)
    CompositeGlare glare_;
    CompositeTarget target_;
    std::optional<TonemapEffect> tonemap_;
    VkFormat output_format_;
    bool bypassed_ = false;  // set_bypassed
};

}  // namespace parallax
