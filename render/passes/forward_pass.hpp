#pragma once
// Forward shading of the scene into the HDR eye images (both eyes in one multiview
// scope), then the background where nothing was drawn. Reverse-Z float depth. Reads the
// cascaded shadow map when the scene has a shadow-casting directional light, the spot
// shadow map when it has a shadow-casting spot light (only then: otherwise nobody reads
// that shadow pass and the graph drops it).
#include <array>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/draw_list.hpp"
#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"
#include "render/passes/ao_pass.hpp"
#include "render/passes/display_image.hpp"
#include "render/roofline.hpp"
#include "render/scene/effects.hpp"
#include "render/scene_gpu.hpp"

namespace parallax {

constexpr VkFormat kHdrColorFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;

// Measurement only (RendererOptions::forward_ablation; mirrors ABLATE_* / UNDO_* in
// shaders/material.glsl): drop one part of the forward pass's work, or undo one of its
// optimisations, to see what it costs (docs/performance.md).
enum ForwardAblation : uint32_t {
    kAblateIbl = 1,                // no environment lighting
    kAblateLights = 2,             // no punctual lights
    kAblateMaterial = 4,           // a constant material, no per-fragment table read
    kAblateShading = 8,            // base colour only
    kUndoConstantLightLoop = 16,   // the light loop bounded by the uniform count
    kUndoNoDiscard = 32,           // keep the alpha-mask discard without masked materials
    kUndoFrontToBack = 64,         // opaque draws in scene order
};
inline OpaqueOrder opaque_order(uint32_t ablation) {
    return (ablation & kUndoFrontToBack) ? OpaqueOrder::Scene : OpaqueOrder::FrontToBack;
}

// Where a forward pass draws: the eye images (the default), or a foveated frame's inset
// (render/foveation.hpp): its own images at a fixed size, its own uniform block (the
// frame's with the inset's sub-frustum eyes).
struct ForwardTarget {
    std::string pass = "forward";
    std::string color = "hdr_color";
    std::string depth = "depth";
    std::optional<VkExtent2D> fixed_extent;  // nullopt: the render size (and the governor's scale)
    VkBuffer uniforms = VK_NULL_HANDLE;      // null: the frame's
};

class ForwardPass final : public RenderPass {
public:
    ForwardPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                uint32_t ablation = 0, ForwardTarget target = {});

    // Multiplies the ambient term by ambient obscurance (render/passes/ao_pass.hpp, kAoImage;
    // a foveated frame's inset: kAoInsetImage) from the next compile on, and with indirect
    // "bleeding" adds the occluders' colour (kAoBleedingImage; the inset:
    // kAoBleedingInsetImage); call before the graph compiles.
    void read_obscurance(const AoEffect& ao, std::string image = kAoImage, std::string bleeding = kAoBleedingImage) {
        ao_ = ao;
        ao_image_ = std::move(image);
        bleeding_image_ = std::move(bleeding);
    }

    // The environment lighting's cost level (brdf.glsl IBL_LEVEL: 0 the split sum, 1 the
    // analytic BRDF fit, 2 also the irradiance map for the reflection), from the next
    // compile: the pipelines are built again with it.
    void set_ibl_level(uint32_t level) { ibl_level_ = level; }
    uint32_t ibl_level() const { return ibl_level_; }

    // Write the display image (kDisplayColorImage: clamped, sRGB-encoded, 8 bits) instead of
    // the HDR image, from the next compile (shaders/forward_output.glsl): for a frame with
    // nothing between this pass and the display encoding, which then needs no composite
    // (StereoRenderer::writes_display_directly). Not with blended materials (blending is
    // linear) nor multisampled (the resolve averages linear values).
    void set_display_output(bool on) { display_output_ = on; }
    bool display_output() const { return display_output_; }

    std::string name() const override { return target_.pass; }
    // A fixed-size target's new size, from the next compile (a foveated frame's inset).
    void set_fixed_extent(VkExtent2D extent) { target_.fixed_extent = extent; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

    // One list for every view (multiview draws both eyes at once).
    void set_draws(DrawList draws) {
        draws_ = {draws, std::move(draws)};
        recorded_ = {};
    }
    // One list per eye, for the two-pass fallback (a foveated frame's inset, culled to each
    // eye's own sub-frustum); a multiview scope draws eye 0's, so it must hold both eyes'.
    void set_eye_draws(std::array<DrawList, 2> draws) {
        draws_ = std::move(draws);
        recorded_ = {};
    }
    // What record() issued since set_draws(): draw calls, descriptor-set and pipeline
    // binds, every view scope counted (the two-pass fallback records the pass once per eye).
    struct RecordedCommands {
        uint32_t draw_calls = 0;
        uint32_t descriptor_binds = 0;
        uint32_t pipeline_binds = 0;
    };
    RecordedCommands recorded() const { return recorded_; }
    // Bilinear fetches per pixel forward.frag does for these draws (the material with the
    // most, trilinear counted as two): the roofline's fetch bound of this pass.
    FetchMix fetches_per_pixel(const DrawList& draws) const;

private:
    // What a material variant's pipeline fixes by specialisation (ForwardPass::specialization).
    struct ShaderVariant {
        uint32_t models;       // SCENE_SHADING_MODELS: a bit per model the shader handles
        bool mask;             // SCENE_HAS_ALPHA_MASK
        bool specular_aa;      // SPECULAR_AA
        uint32_t textures;     // MATERIAL_TEXTURES: a bit per texture slot
        uint32_t model;        // MATERIAL_MODEL (kFromTable: the material table's)
        uint32_t alpha_mode;   // MATERIAL_ALPHA_MODE (kFromTable: the material table's)
    };
    void write_graph_images(const PassSetup& setup);
    vk::GraphicsPipelineDesc geometry_pipeline_desc(const PassSetup& setup) const;
    std::vector<uint32_t> specialization(const ShaderVariant& variant, bool multisampled, bool per_vertex = false) const;
    uint32_t light_count() const;
    uint32_t light_types() const;
    ShaderVariant scene_wide_variant() const;
    ShaderVariant material_variant(const Material& material) const;
    void build_material_pipelines(vk::GraphicsPipelineDesc desc, bool multisampled);
    void build_sky_pipeline(vk::GraphicsPipelineDesc desc, bool multisampled);
    void bind_scene_geometry(VkCommandBuffer cmd) const;
    // Per material index, [0] shaded per pixel, [1] per vertex (DrawItem::per_vertex).
    using MaterialPipelines = std::array<std::vector<VkPipeline>, 2>;
    // Each item with its material's pipeline of `pipelines` (opaque_ or blended_).
    void draw_items(const PassContext& ctx, const std::vector<DrawItem>& items, const MaterialPipelines& pipelines);
    // The material indices the scene's primitives use (sorted, once each).
    std::vector<uint32_t> used_materials() const;
    vk::Image make_shadow_standin(uint32_t binding, uint32_t layers);

    vk::VulkanContext& ctx_;
    const Scene& scene_;
    const SceneGpu& gpu_;
    const FrameResources& frame_;
    uint32_t ablation_ = 0;  // ForwardAblation bits
    ForwardTarget target_;
    std::array<DrawList, 2> draws_;  // per eye (the same list twice unless set_eye_draws)
    RecordedCommands recorded_;
    vk::Handle<VkDescriptorSetLayout> frame_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet frame_set_ = VK_NULL_HANDLE;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    uint32_t ibl_level_ = 0;           // set_ibl_level
    uint32_t pipeline_ibl_level_ = 0;  // the level the pipelines were built with
    bool display_output_ = false;           // set_display_output
    bool pipeline_display_output_ = false;  // what the pipelines were built for
    // One pipeline per material variant (its shading model, texture slots, mask and specular
    // AA as specialisation constants: ForwardPass::prepare), keyed by those constants and
    // shared by the materials of one variant; opaque_ and blended_ hold each material's.
    std::map<std::vector<uint32_t>, vk::Handle<VkPipeline>> variants_;
    MaterialPipelines opaque_;
    MaterialPipelines blended_;
    vk::Handle<VkPipeline> sky_;
    bool shadowed_ = false;            // the scene has a shadow-casting directional light
    vk::Image shadow_standin_;         // 2-layer 1×1 stand-in for the shadow map otherwise
    bool spot_shadowed_ = false;       // the scene has a shadow-casting spot light
    vk::Image spot_shadow_standin_;    // 1×1 stand-in for the spot shadow map otherwise
    vk::Handle<VkSampler> shadow_sampler_;
    std::optional<AoEffect> ao_;       // with ambient obscurance
    std::string ao_image_;             // the (A, weight) image it reads
    std::string bleeding_image_;       // with bleeding: the (Σ L, disoccluded) image it reads
    vk::Image ao_standin_;             // bound without it (never read: SCENE_HAS_AO off)
    vk::Image bleeding_standin_;       // bound without colour bleeding (never read)
};

}  // namespace parallax
