#pragma once
// The public face of the renderer: give it a device, a headset and a scene; each call to
// render() draws both eyes for one head pose through the render graph and reports the
// GPU time of every pass. read_back() returns the panel images (and HDR eye images).
#include <array>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/foveation.hpp"
#include "render/graph/gpu_timer.hpp"
#include "render/graph/render_graph.hpp"
#include "render/effect_samples.hpp"
#include "render/hmd/hmd_profile.hpp"
#include "render/lens_mesh.hpp"
#include "render/ibl/environment_lighting.hpp"
#include "render/roofline.hpp"
#include "render/scene/scene.hpp"
#include "render/shadow_cascades.hpp"
#include "render/stereo_views.hpp"
#include "tracking/pose.hpp"

namespace parallax {

namespace vk {
class VulkanContext;
}
class SceneGpu;
class FrameResources;
class ForwardPass;
class ShadowPass;
class SpotShadowPass;
class LuminancePass;
class ExposurePass;
class CompositePass;
struct CompositeGlare;
struct CompositeInsetField;
struct CompositeTarget;
class BloomBrightPass;
class BloomBlurPass;
class FlarePass;
class DofPass;
class VelocityPass;
class MotionBlurPass;
class MotionHistoryPass;
class MotionTilesPass;
class MotionNeighboursPass;
class FxaaPass;
class FullscreenPass;
class ShaftsPass;
class AoDepthPass;
class AoPass;
class AoUpsamplePass;
class AoHistoryPass;
class AoInsetPass;
class ShaftsApplyPass;
class BlockSumPass;
struct DrawList;

// How the panel pass distorts (docs/rendering.md, "Lens mesh"): the static lens mesh
// (pass `lens_mesh`, the default) or the per-pixel formula (pass `distortion`, the reference).
enum class DistortionPath { Mesh, PerPixel };
// "mesh", "per-pixel"; parse throws InputError naming `--distortion` for anything else.
const char* to_string(DistortionPath path);
DistortionPath parse_distortion_path(const std::string& text);

// Which foveation a frame runs (`--foveation`; docs/rendering.md, "Foveated rendering").
enum class FoveationChoice {
    Scene,  // the scene's "foveation" block, none without one
    Off,    // every pixel at the eye resolution, whatever the scene says
    Fixed,  // the scene's block, or Foveation's defaults without one
};
// "off", "fixed"; parse throws InputError naming `--foveation` for anything else.
FoveationChoice parse_foveation_choice(const std::string& text);

struct RendererOptions {
    StereoMode stereo = StereoMode::Multiview;
    bool distortion = true;  // false: the undistorted `panel_resample` pass
    DistortionPath distortion_path = DistortionPath::Mesh;
    // Per axis per eye (lens_mesh.hpp); 0: the smallest density measured within 0.1 px on
    // this headset (lens_mesh_cells_for; `--lens-mesh-cells 0`).
    uint32_t lens_mesh_cells = kDefaultLensMeshCells;
    bool hdr_output = false;        // keep the HDR eye images for read_back()
    bool depth_output = false;      // keep the eye depth (resolved, reverse-Z) for read_back()
    // Keep ambient obscurance's accessibility (render/passes/ao_pass.hpp kAoImage) for
    // read_back(): with effects.ao only (tests, `tradeoff --knob ao`).
    bool ao_output = false;
    // Keep the display-encoded eye images (after the post filter, before the lens) for
    // read_back(): what anti-aliasing changes, at render resolution (`tradeoff --knob
    // antialiasing`).
    bool display_output = false;
    float resolution_scale = 1.0f;  // of the eye resolution; the governor's first knob
    bool panel_follows_scale = false;  // scale the panel passes too (simulated displays only)
    // One cascade set per eye instead of one shared set: only to measure what sharing saves.
    bool shadow_per_eye = false;
    // Instances entirely farther than this (m) are shaded per vertex (Gouraud); infinity:
    // only materials that ask for it. The governor's "shading rate" knob moves it.
    float per_vertex_beyond = std::numeric_limits<float>::infinity();
    // Image-based-lighting precompute settings; empty: default_ibl_settings() (disk cache on).
    // `parallax tradeoff --knob ibl` sets the sample counts and turns the cache off.
    std::optional<IblSettings> ibl;
    // Measurement only (`parallax bench --forward-ablation`): ForwardAblation bits, each
    // dropping or undoing one part of the forward pass's work. 0 in every real frame.
    uint32_t forward_ablation = 0;
    // Pipeline-statistics counters per pass in FrameStats::pass_counters (`parallax
    // budget`); off, a frame creates and records no queries.
    bool work_counters = false;
    // Samples per pixel of the geometry passes (`--msaa`); nullopt: the scene's
    // antialiasing.msaa. A count the device lacks is an InputError naming the ones it has.
    std::optional<uint32_t> msaa;
    FoveationChoice foveation = FoveationChoice::Scene;
    // Replaces the scene's settings when foveation runs (`parallax tradeoff --knob foveation`).
    std::optional<Foveation> foveation_settings;
    // Measurement and tests only: false draws the whole draw list into a foveated frame's
    // inset instead of the instances its sub-frustum sees (the unculled reference).
    bool inset_cull = true;
    // Measurement and tests only: false draws every lens-mesh triangle of a foveated frame
    // with the blend shader (both images fetched everywhere) instead of its region's variant.
    bool lens_mesh_split = true;
    // The forward pass may write the display image itself where nothing reads its HDR output
    // (StereoRenderer::writes_display_directly); false: always through the composite
    // (tests compare the two paths).
    bool display_from_forward = true;
    // The environment lighting's cost level the renderer starts at (set_ibl_level; tests and
    // measurement: a renderer built at the level a governor's knob turns to).
    int ibl_level = 0;
};

// Pixels one eye shades in the forward pass and the HDR chain: the whole field (at the
// periphery's scale when foveated) and the inset (0 without foveation).
struct ShadedPixels {
    uint64_t periphery = 0;
    uint64_t centre = 0;
    uint64_t total() const { return periphery + centre; }
};

// What the report's "distortion" field says: "mesh", "per-pixel" or "off".
const char* distortion_label(const RendererOptions& options);

// The tone mapper's meter (section 4.1), one for both eyes: this frame's geometric-mean
// luminance Y' (the digest's XYZ Y) and the adapted luminance the frame was mapped with.
struct Exposure {
    double frame_luminance = 0.0;
    double adapted_luminance = 0.0;
};

struct FrameStats {
    std::vector<PassTime> passes;  // in execution order
    std::optional<Exposure> exposure;  // only when the scene asks for tone mapping
    double gpu_ms = 0.0;           // sum over passes
    double cpu_record_ms = 0.0;    // culling, uniforms, command recording
    uint32_t draws = 0;             // instances in the draw list
    uint32_t culled = 0;
    // Foveated only: instances the inset's forward pass drew, per eye (multiview draws one
    // list for both eyes, the same count twice).
    std::array<uint32_t, 2> inset_draws{};
    uint32_t draw_calls = 0;        // vkCmdDraw* the forward pass recorded (every view scope)
    uint32_t descriptor_binds = 0;  // vkCmdBindDescriptorSets the forward pass recorded
    uint32_t pipeline_binds = 0;    // vkCmdBindPipeline the forward pass recorded
    uint64_t uploaded_bytes = 0;    // host writes into GPU memory for this submit (uniforms)
    std::vector<PassCounters> pass_counters;  // with RendererOptions::work_counters, in order
};

struct StereoImages {
    uint32_t panel_width = 0, panel_height = 0;
    std::array<std::vector<uint8_t>, 2> panel;  // RGBA8, sRGB-encoded, rows top to bottom
    uint32_t hdr_width = 0, hdr_height = 0;     // the render resolution: of hdr, depth and display
    std::array<std::vector<float>, 2> hdr;      // linear RGBA, render resolution (if hdr_output)
    std::array<std::vector<float>, 2> depth;    // reverse-Z (0 far), render resolution (if depth_output)
    // RGBA8, sRGB-encoded, render resolution (if display_output): the image the lens pass reads.
    std::array<std::vector<uint8_t>, 2> display;
    // Ambient obscurance's accessibility A in [0, 1] (1 − A: the obscurance), render
    // resolution (if ao_output): the (A·w, w) the forward pass reads, divided.
    std::array<std::vector<float>, 2> ao;
};

// One-off work done at set-up, before the first frame (not a render-graph pass).
struct SetupStep {
    std::string step;     // "ibl": the image-based-lighting precomputation
    double ms = 0.0;      // wall time, GPU waits included
    bool cached = false;  // loaded from the disk cache instead of computed
};

class StereoRenderer {
public:
    // The renderer keeps `scene` by reference (passes and culling read it every frame, and a
    // copy of its geometry would double the memory): it must outlive the renderer, so a
    // temporary scene is refused at compile time.
    StereoRenderer(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, const RendererOptions& options);
    StereoRenderer(vk::VulkanContext& ctx, const HmdProfile& hmd, Scene&& scene, const RendererOptions& options) = delete;
    ~StereoRenderer();
    StereoRenderer(const StereoRenderer&) = delete;
    StereoRenderer& operator=(const StereoRenderer&) = delete;

    // One submit: scene and panel passes for `head`, no timewarp. `display_time_ns` is the
    // frame's predicted display time: time-dependent effects (adaptation, blur) step by
    // the difference to the previous frame's (docs/frame-loop.md, "Δt"); without one, or
    // after a jump back or a pause longer than time_jump_s(), the frame is a first frame.
    FrameStats render(const Pose& head, std::optional<int64_t> display_time_ns = std::nullopt);
    // Two submits for late latching: the scene for the predicted pose, then — with a
    // newer pose — the panel passes, which timewarp (rotation only) to it.
    FrameStats render_scene(const Pose& render_pose, std::optional<int64_t> display_time_ns = std::nullopt);
    FrameStats composite(const Pose& display_pose);
    StereoImages read_back();

    void set_resolution_scale(float scale);
    void set_stereo_mode(StereoMode mode);
    void set_per_vertex_beyond(float metres) { options_.per_vertex_beyond = metres; }
    float per_vertex_beyond() const { return options_.per_vertex_beyond; }
    // The governor's anti-aliasing knobs (runtime/antialiasing_knobs.hpp), taking effect
    // at the next render()/render_scene(). Each change recompiles the graph — new
    // attachments and pipelines, history images restarted — so it is a hitch frame, not a
    // uniform: for a governor with hysteresis, not per frame. `samples` must be one of
    // supported_sample_counts() (std::logic_error otherwise).
    void set_msaa(uint32_t samples);
    // The post filter the scene asked for, on or off: off, the panel pass reads composite's
    // image and the graph culls the filter. Turning on a filter the scene did not ask for,
    // or any change while display_output is read back, is a std::logic_error.
    void set_post_filter(PostFilter post);
    PostFilter post_filter() const;  // what runs now (the reports' "antialiasing.post")
    // The governor's effect knobs (runtime/effect_knobs.hpp): the effects' sample counts,
    // applied like set_msaa at the next render()/render_scene() by rebuilding the passes
    // whose count changed and recompiling (a hitch frame, history images restarted).
    // A field of 0 leaves that effect as it is (so several knobs can each set their own);
    // a count for an effect the scene does not have, or below 0, is a std::logic_error.
    void set_effect_samples(const EffectSamples& samples);
    EffectSamples effect_samples() const;  // what runs now
    // The fewest samples of each effect the scene has that still make it and still cost less
    // than one more: bloom 3 taps, DoF and motion blur 2; shafts 8 and AO 4, but never under
    // M² (with M×M blocks a pixel takes max(N / M², 1) samples, so below M² every N is M²'s
    // estimate at M²'s cost). 0 for an effect the scene does not have.
    EffectSamples fewest_effect_samples() const;
    // The governor's shadow knob (runtime/shadow_knob.hpp): texels per side of every cascade
    // of the directional light's shadow map, applied like set_effect_samples at the next
    // render()/render_scene() by rebuilding the shadow pass (the graph re-allocates the map)
    // and recompiling. 0: the scene has no cascaded shadows (what runs); a resolution
    // without them, or one outside [64, 16384], is a std::logic_error.
    void set_shadow_resolution(uint32_t texels);
    uint32_t shadow_resolution() const;
    // The governor's environment-lighting knob (runtime/ibl_knob.hpp): 0 the split sum, 1 its
    // BRDF table replaced by an analytic fit, 2 also the reflection read from the irradiance
    // map (shaders/brdf.glsl, IBL_LEVEL), applied like set_shadow_resolution at the next
    // render()/render_scene() by rebuilding the forward passes' pipelines. A level outside
    // [0, ibl_level_count()) is a std::logic_error.
    void set_ibl_level(int level);
    int ibl_level() const;
    // 3 with an environment and a GGX material (metallic-roughness or PBS) to light, else 1.
    int ibl_level_count() const;
    // The governor's foveation knobs (runtime/foveation_knobs.hpp), from the next
    // render()/render_scene(): the periphery's scale only resizes the graph's render area
    // (as set_resolution_scale does); the inset's size resizes the inset's images and
    // reclassifies the lens mesh's regions, a recompile (a hitch frame, as set_msaa).
    // std::logic_error without foveation or outside the scene file's bounds.
    void set_periphery_scale(float scale);
    void set_inset(float inset);
    std::vector<std::string> pass_names() const { return graph_.pass_names(); }
    // A pause longer than this resets the history images (5 τ of the slower adaptation).
    double time_jump_s() const;
    // Empty for a scene without an environment: it does no image-based-lighting work.
    std::vector<SetupStep> setup_steps() const;
    // For presentation: the panel image (2 layers, RGBA8 holding sRGB-encoded bytes, in
    // TRANSFER_SRC_OPTIMAL after render()/composite()) and the viewport actually drawn
    // in it (smaller than the image when the panel follows the resolution scale).
    const vk::Image& panel_image() const { return graph_.image("panel"); }
    VkExtent2D panel_extent() const { return graph_.extents().panel_rendered(); }
    // How the passes' GPU timestamps are put on the host clock (gpu_timer.hpp).
    const char* gpu_timestamp_calibration() const { return timer_.calibration(); }
    const HmdProfile& hmd() const { return hmd_; }
    // What the frame for `head` does, pass by pass, for `parallax bench --roofline`: its
    // sizes, its visible triangles and each pass's fetches per pixel (render/roofline.hpp).
    RooflineWork roofline_work(const Pose& head) const;
    const RendererOptions& options() const { return options_; }
    // What anti-aliasing the frames run (the reports' "antialiasing").
    uint32_t msaa_samples() const { return samples_; }
    // Whether the frame's forward pass writes the display image itself, with no composite
    // (as of the last compile; docs/rendering.md, "The display image from the forward pass").
    bool display_from_forward() const;
    // The lens mesh's cells per axis per eye (RendererOptions::lens_mesh_cells, or the
    // headset's measured one for 0); 0 without a lens mesh.
    uint32_t lens_mesh_cells() const;
    std::vector<std::string> multisampled_passes() const { return graph_.multisampled_passes(); }
    VkResolveModeFlagBits depth_resolve_mode() const { return graph_.depth_resolve_mode(); }
    bool transient_lazily_allocated() const { return graph_.transient_lazily_allocated(); }
    bool alpha_to_coverage() const;
    bool writes_display_directly() const;
    bool specular_antialiasing() const { return scene_.antialiasing.specular; }
    // The foveation the frames run (nullopt: none) and, when they do, each eye's inset.
    const std::optional<Foveation>& foveation() const { return foveation_; }
    const std::array<InsetRegion, 2>& inset_regions() const { return insets_; }
    ShadedPixels shaded_pixels(int eye) const;
    // The lens-mesh pass's triangles per LensRegion (render/foveation.hpp), both eyes;
    // nullopt when the panel pass is not the lens mesh.
    std::optional<std::array<uint32_t, kLensRegions>> lens_region_triangles() const;

private:
    void compile();
    void apply_antialiasing_changes();
    bool apply_foveation_changes();  // true: the graph needs a compile
    FrameStats draw(const Pose& head, FramePhase phase);
    void prepare_frame(const Pose& head, FrameStats& stats);
    void update_shadows(const std::array<EyeView, 2>& eyes);
    void update_spot_shadow();
    void submit(FramePhase phase, FrameStats& stats);
    void advance_time(std::optional<int64_t> display_time_ns);
    void add_shafts_passes(const Scene& scene);
    void add_ao_passes(const Scene& scene);
    void add_camera_passes(const Scene& scene);
    void update_motion(const std::array<EyeView, 2>& eyes);
    void update_previous_view_projection(const std::array<EyeView, 2>& eyes);
    void reset_motion_history();
    std::unique_ptr<MotionBlurPass> make_motion_blur(const MotionBlurEffect& blur) const;
    void add_glare_passes(const Scene& scene);
    void add_bloom_roofline_work(RooflineWork& work) const;
    void check_foveation_supported() const;
    void add_inset_passes();
    // The inset's passes' view of the periphery's effects (docs/rendering.md, "Foveated
    // rendering", "Effects on the inset").
    void add_inset_shafts(VkExtent2D size);
    void add_inset_ao(VkExtent2D size);
    std::array<glm::vec4, 2> inset_field_maps() const;
    void set_inset_draws(const DrawList& draws, const std::array<EyeView, 2>& eyes, const Pose& head, FrameStats& stats);
    // FXAA's instance for the inset, and the inset images the lens mesh reads (filtered or
    // not; docs/rendering.md, "Foveated rendering", "Anti-aliasing on the inset").
    void add_inset_post_filter(VkExtent2D size);
    // The inset composite's glare and camera blur: the periphery's, read at its pixels' field position.
    CompositeGlare inset_composite_glare() const;
    CompositeTarget inset_composite_target(VkExtent2D size) const;
    const char* inset_display_image() const;
    float periphery_scale() const { return foveation_ ? foveation_->periphery_scale : 1.0f; }
    // What read_back()'s HDR images are: the linear image tone mapping reads (after bloom
    // and flare when the scene has them).
    const char* hdr_output_image() const;
    // The display-encoded eye image the panel pass reads: the post filter's, else composite's.
    const char* display_image() const;

    vk::VulkanContext& ctx_;
    HmdProfile hmd_;
    const Scene& scene_;
    RendererOptions options_;
    uint32_t samples_ = 1;  // MSAA samples per pixel (checked against the device)
    std::unique_ptr<SceneGpu> scene_gpu_;
    std::unique_ptr<FrameResources> frame_;
    std::unique_ptr<ShadowPass> shadow_;  // only with a shadow-casting directional light
    std::unique_ptr<SpotShadowPass> spot_shadow_;  // only with a shadow-casting spot light
    std::unique_ptr<ForwardPass> forward_;
    std::unique_ptr<ShaftsPass> shafts_;  // these only with a medium (light shafts)
    std::unique_ptr<BlockSumPass> shafts_sum_x_;  // these two only when interleaved with M > 1
    std::unique_ptr<BlockSumPass> shafts_sum_y_;
    std::unique_ptr<ShaftsApplyPass> shafts_apply_;
    std::unique_ptr<AoDepthPass> ao_depth_;  // these only with effects.ao (ambient obscurance)
    std::unique_ptr<AoPass> ao_;
    std::unique_ptr<BlockSumPass> ao_sum_x_;  // these two only when interleaved with M > 1
    std::unique_ptr<BlockSumPass> ao_sum_y_;
    std::unique_ptr<AoUpsamplePass> ao_upsample_;  // only at ½ or ¼ size
    std::unique_ptr<BlockSumPass> ao_bleed_sum_x_;  // these three only with indirect "bleeding"
    std::unique_ptr<BlockSumPass> ao_bleed_sum_y_;  // (the sums also only with M > 1)
    std::unique_ptr<AoHistoryPass> ao_history_;
    std::unique_ptr<DofPass> dof_;  // only with depth of field
    std::unique_ptr<VelocityPass> velocity_;  // these four only with motion blur
    std::unique_ptr<MotionTilesPass> motion_tiles_;  // velocity dilation
    std::unique_ptr<MotionNeighboursPass> motion_neighbours_;
    std::unique_ptr<MotionBlurPass> motion_blur_;
    std::unique_ptr<MotionHistoryPass> motion_history_;  // only with an exposure beyond one refresh
    // Motion blur's history: empty on a first frame (after compile or a time jump).
    std::optional<std::array<glm::mat4, 2>> previous_view_projection_;
    std::vector<glm::mat4> previous_world_;
    // The render-size image the meter, the bloom and the composite read: the forward
    // colour (with a medium the light shafts are drawn onto it first).
    std::string tone_map_input_;
    // The half-size image of the last camera effect (DoF, motion blur) the composite merges; empty: none.
    std::string camera_blur_image_;
    std::unique_ptr<LuminancePass> luminance_;  // these two only with tone mapping
    std::unique_ptr<ExposurePass> exposure_;
    std::unique_ptr<vk::Image> bloom_standin_;  // the exposure without tone mapping (never read)
    std::unique_ptr<BloomBrightPass> bloom_bright_;  // these three only with bloom
    std::unique_ptr<BloomBlurPass> bloom_blur_x_;
    std::unique_ptr<BloomBlurPass> bloom_blur_y_;
    std::unique_ptr<FlarePass> flare_;  // only with a flare and a directional light
    std::unique_ptr<CompositePass> composite_;
    std::unique_ptr<FxaaPass> fxaa_;  // only with antialiasing.post = "fxaa"
    bool post_filter_on_ = false;     // fxaa_ feeds the panel pass
    std::optional<uint32_t> pending_samples_;     // set_msaa, applied between frames
    std::optional<bool> pending_post_filter_on_;  // set_post_filter, likewise
    std::optional<EffectSamples> pending_effect_samples_;  // set_effect_samples, likewise
    Effects effects_;  // the scene's effects with the governor's sample counts
    bool apply_effect_sample_changes();  // true when a pass was rebuilt
    std::optional<CascadeSettings> cascades_;  // the shadowed light's, with the knob's resolution
    std::optional<uint32_t> pending_shadow_resolution_;  // set_shadow_resolution, likewise
    bool apply_shadow_resolution_change();  // true when the shadow pass was rebuilt
    std::optional<int> pending_ibl_level_;   // set_ibl_level, likewise
    bool apply_ibl_level_change();           // true when the forward pipelines change
    std::optional<float> pending_periphery_scale_, pending_inset_;  // set_periphery_scale, set_inset
    std::unique_ptr<FullscreenPass> panel_;  // lens_mesh, distortion or panel_resample
    // Foveated rendering (only with foveation_): the inset's uniforms and passes.
    std::optional<Foveation> foveation_;
    std::array<InsetRegion, 2> insets_{};
    std::unique_ptr<InsetUniforms> inset_uniforms_;
    std::unique_ptr<ForwardPass> forward_inset_;
    std::unique_ptr<CompositePass> composite_inset_;
    std::unique_ptr<ShaftsApplyPass> shafts_apply_inset_;  // with a medium
    std::unique_ptr<AoInsetPass> ao_inset_;                // with effects.ao
    std::unique_ptr<FxaaPass> fxaa_inset_;  // only with antialiasing.post = "fxaa"
    RenderGraph graph_;
    GpuTimer timer_;
    std::unique_ptr<PassStatistics> counters_;  // only with RendererOptions::work_counters
    uint64_t uploaded_before_ = 0;              // FrameResources::uploaded_bytes() at the last submit
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
    Pose rendered_pose_;
    std::optional<int64_t> last_display_time_ns_;
};

}  // namespace parallax
