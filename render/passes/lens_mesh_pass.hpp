#pragma once
// The default panel pass (`--distortion mesh`): lens distortion, chromatic-aberration
// pre-compensation and rotational timewarp by a static per-eye grid mesh
// (render/lens_mesh.hpp), the way headset compositors do it. The mesh is uploaded once;
// per frame only the timewarp rotation in the uniforms changes. Panel pixels outside the
// lens's view of the eye image are covered by no triangle: cleared black, never shaded.
// The per-pixel formula it approximates stays as DistortionPass (`--distortion per-pixel`).
#include <array>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "render/foveation.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/passes/fullscreen_pass.hpp"
#include "render/vk/buffer.hpp"

namespace parallax {

// A foveated frame's inset (render/foveation.hpp), which the pass blends over the eye image.
struct LensMeshInset {
    std::string image;                        // the inset's display-encoded images
    std::array<glm::vec4, 2> uv_from_field;   // per eye: InsetRegion::uv_from_field
    float blend = 0.1f;                       // Foveation::blend
    // Draw each triangle with the shader variant its region needs (render/foveation.hpp,
    // LensRegion): the periphery's image only outside the inset, the inset's only inside
    // the band, both in the band. false: every triangle blends (measurement and tests only).
    bool split = true;
};

class LensMeshPass final : public FullscreenPass {
public:
    // `input`: the display-encoded eye images (display_color, or the post filter's output).
    LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                 std::string input = "display_color", std::optional<LensMeshInset> inset = std::nullopt);

    std::string name() const override { return "lens_mesh"; }
    PassIO declare() const override;
    uint32_t cells() const { return cells_; }
    uint32_t triangles() const { return triangles_; }
    // Triangles per LensRegion, both eyes (a foveated, split pass; all Band when not split,
    // all Periphery without foveation).
    std::array<uint32_t, kLensRegions> region_triangles() const;
    // A foveated frame's new inset (its uv maps): the regions are classified again and the
    // index buffer rebuilt (the caller recompiles: the inset's images change size too).
    void set_inset_map(const std::array<glm::vec4, 2>& uv_from_field);
    // The inset's display images to read from the next compile on: the inset's FXAA output
    // or, with the post filter turned off, display_color_inset (the caller recompiles).
    void set_inset_image(std::string image);

protected:
    void describe(vk::GraphicsPipelineDesc& desc) const override;
    void draw(const PassContext& ctx) override;
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;

private:
    LensMeshPass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd, uint32_t cells,
                 std::string input, std::optional<LensMeshInset> inset, vk::Image standin);
    void upload_mesh();
    void draw_region(const PassContext& ctx, size_t region);

    vk::Image inset_standin_;  // bound at binding 2 when not foveated (never read then)
    std::optional<LensMeshInset> inset_;
    uint32_t cells_;
    size_t periphery_variant_ = 0, inset_variant_ = 0;  // bind_variant's numbers (split only)
    uint32_t triangles_ = 0;
    vk::VulkanContext& ctx_;
    HmdProfile hmd_;
    const FrameResources& frame_;  // its timewarp decides whether the regions hold (draw)
    // Per LensRegion, per eye: the index range. The buffer holds the regions in order, each
    // eye 0's triangles then eye 1's, so one multiview draw covers a region's both eyes.
    std::array<std::array<uint32_t, 2>, kLensRegions> first_index_{}, index_count_{};
    vk::Buffer vertices_;
    vk::Buffer indices_;
};

}  // namespace parallax
