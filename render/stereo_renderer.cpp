#include "render/stereo_renderer.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <utility>

#include <glm/gtc/packing.hpp>

#include "render/draw_list.hpp"
#include "render/frame_resources.hpp"
#include "render/passes/block_sum_pass.hpp"
#include "render/passes/bloom_pass.hpp"
#include "render/passes/composite_pass.hpp"
#include "render/passes/distortion_pass.hpp"
#include "render/passes/dof_pass.hpp"
#include "render/passes/exposure_pass.hpp"
#include "render/passes/flare_pass.hpp"
#include "render/passes/fxaa_pass.hpp"
#include "render/passes/forward_pass.hpp"
#include "render/passes/lens_mesh_pass.hpp"
#include "render/passes/luminance_pass.hpp"
#include "render/passes/motion_blur_pass.hpp"
#include "render/passes/motion_history_pass.hpp"
#include "render/passes/motion_tiles_pass.hpp"
#include "render/passes/shadow_pass.hpp"
#include "render/passes/ao_depth_pass.hpp"
#include "render/passes/ao_pass.hpp"
#include "render/passes/shafts_pass.hpp"
#include "render/passes/spot_shadow_pass.hpp"
#include "render/passes/velocity_pass.hpp"
#include "render/scene/scene_bounds.hpp"
#include "render/shadow_cascades.hpp"
#include "render/scene_gpu.hpp"
#include "render/stereo_views.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/check.hpp"
#include "render/vk/vulkan_context.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

constexpr uint32_t kMaxTimedPasses = 32;
// The forward pass's output: what the HDR chain starts from.
constexpr const char* kForwardColor = "hdr_color";
// Without adaptation, a pause this long still resets the history images.
constexpr double kDefaultTimeJumpS = 0.5;

std::vector<uint8_t> read_layer(vk::VulkanContext& ctx, const vk::Image& image, uint32_t layer, VkExtent2D extent,
                                size_t bytes_per_pixel) {
    const VkImageAspectFlags aspect = image.aspect();
    const size_t bytes = size_t(extent.width) * extent.height * bytes_per_pixel;
    vk::Buffer staging(ctx, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostVisible);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        VkBufferImageCopy copy{};
        copy.imageSubresource = {aspect, 0, layer, 1};
        copy.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1, &copy);
    });
    std::vector<uint8_t> out(bytes);
    std::memcpy(out.data(), staging.mapped(), bytes);
    return out;
}

std::vector<float> halves_to_floats(const std::vector<uint8_t>& bytes) {
    std::vector<float> out(bytes.size() / 2);
    for (size_t i = 0; i < out.size(); ++i) {
        uint16_t h;
        std::memcpy(&h, &bytes[2 * i], 2);
        out[i] = glm::unpackHalf1x16(h);
    }
    return out;
}

// The frame's MSAA count: --msaa, else the scene's; one the device renders, or bad input.
uint32_t frame_samples(const vk::VulkanContext& ctx, const Scene& scene, const RendererOptions& options) {
    const uint32_t wanted = options.msaa.value_or(scene.antialiasing.msaa);
    const std::vector<uint32_t> counts = supported_sample_counts(ctx);
    if (std::find(counts.begin(), counts.end(), wanted) != counts.end()) return wanted;
    std::string list;
    for (uint32_t n : counts) list += (list.empty() ? "" : ", ") + std::to_string(n);
    const std::string what = options.msaa ? "--msaa" : scene.name + ": antialiasing.msaa";
    throw InputError(what + " " + std::to_string(wanted) + ": device '" + ctx.device_name() +
                     "' supports only " + list + " samples per pixel");
}

// `input`: the display-encoded eye images the panel pass resamples.
std::unique_ptr<FullscreenPass> make_panel_pass(vk::VulkanContext& ctx, const FrameResources& frame, const HmdProfile& hmd,
                                                const RendererOptions& options, const std::string& input,
                                                std::optional<LensMeshInset> inset) {
    if (options.distortion && options.distortion_path == DistortionPath::Mesh)
        return std::make_unique<LensMeshPass>(
            ctx, frame, hmd, options.lens_mesh_cells != 0 ? options.lens_mesh_cells : lens_mesh_cells_for(hmd), input,
            std::move(inset));
    return std::make_unique<DistortionPass>(ctx, frame, options.distortion, input);
}

// The foveated frame's inset images (docs/rendering.md, "Foveated rendering").
constexpr const char* kInsetColor = "hdr_color_inset";
constexpr const char* kInsetDepth = "depth_inset";
constexpr const char* kInsetDisplay = "display_color_inset";
constexpr const char* kInsetFxaa = "display_fxaa_inset";  // with antialiasing.post "fxaa"

std::optional<Foveation> chosen_foveation(const Scene& scene, const RendererOptions& options) {
    if (options.foveation == FoveationChoice::Off) return std::nullopt;
    if (options.foveation == FoveationChoice::Scene && !scene.foveation) return std::nullopt;
    if (options.foveation_settings) return options.foveation_settings;
    return scene.foveation.value_or(Foveation{});
}

}  // namespace

FoveationChoice parse_foveation_choice(const std::string& text) {
    if (text == "off") return FoveationChoice::Off;
    if (text == "fixed") return FoveationChoice::Fixed;
    throw InputError("--foveation: expected off or fixed, got '" + text + "'");
}

const char* to_string(DistortionPath path) { return path == DistortionPath::Mesh ? "mesh" : "per-pixel"; }

DistortionPath parse_distortion_path(const std::string& text) {
    if (text == "mesh") return DistortionPath::Mesh;
    if (text == "per-pixel") return DistortionPath::PerPixel;
    throw InputError("--distortion: expected mesh or per-pixel, got '" + text + "'");
}

const char* distortion_label(const RendererOptions& options) {
    return options.distortion ? to_string(options.distortion_path) : "off";
}

StereoRenderer::StereoRenderer(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                               const RendererOptions& options)
    : ctx_(ctx), hmd_(hmd), scene_(scene), options_(options), samples_(frame_samples(ctx, scene, options)),
      effects_(scene.effects),
      graph_(ctx), timer_(ctx, kMaxTimedPasses) {
    foveation_ = chosen_foveation(scene, options);
    check_foveation_supported();
    scene_gpu_ = std::make_unique<SceneGpu>(ctx, scene);
    frame_ = std::make_unique<FrameResources>(ctx, scene, options.ibl ? *options.ibl : default_ibl_settings());
    if (const auto light = shadowed_light(scene)) {
        cascades_ = cascade_settings(scene.lights[*light]);
        shadow_ = std::make_unique<ShadowPass>(ctx, scene, *scene_gpu_, *frame_, *cascades_, options.shadow_per_eye ? 2 : 1);
    }
    if (const auto light = shadowed_spot_light(scene))
        spot_shadow_ = std::make_unique<SpotShadowPass>(ctx, scene, *scene_gpu_, *frame_,
                                                        spot_shadow_settings(scene.lights[*light]));
    forward_ = std::make_unique<ForwardPass>(ctx, scene, *scene_gpu_, *frame_, options.forward_ablation);
    tone_map_input_ = kForwardColor;
    add_ao_passes(scene);
    add_shafts_passes(scene);
    add_camera_passes(scene);
    if (const auto& tonemap = scene.effects.tonemap) {
        luminance_ = std::make_unique<LuminancePass>(ctx, *frame_, tone_map_input_, tonemap->center_weight);
        exposure_ = std::make_unique<ExposurePass>(ctx, *tonemap);
    }
    add_glare_passes(scene);
    CompositeGlare glare;
    glare.add = bloom_bright_ || flare_;
    glare.camera_blur = camera_blur_image_;
    glare.hdr_output = (glare.add || !camera_blur_image_.empty()) && options.hdr_output;
    composite_ = std::make_unique<CompositePass>(ctx, *frame_, tone_map_input_, scene.effects.tonemap,
                                                 kDisplayColorFormat, glare);
    if (scene.antialiasing.post == PostFilter::Fxaa) fxaa_ = std::make_unique<FxaaPass>(ctx, *frame_, "display_color");
    post_filter_on_ = fxaa_ != nullptr;
    std::optional<LensMeshInset> inset;
    if (foveation_) {
        add_inset_passes();
        inset = LensMeshInset{inset_display_image(), {insets_[0].uv_from_field, insets_[1].uv_from_field},
                              foveation_->blend, options.lens_mesh_split};
    }
    panel_ = make_panel_pass(ctx, *frame_, hmd, options, display_image(), std::move(inset));
    if (options.ibl_level != 0) {
        set_ibl_level(options.ibl_level);
        apply_ibl_level_change();
    }
    if (shadow_) graph_.add_pass(shadow_.get());
    if (spot_shadow_) graph_.add_pass(spot_shadow_.get());
    for (RenderPass* pass : std::initializer_list<RenderPass*>{ao_depth_.get(), ao_.get(), ao_sum_x_.get(),
                                                               ao_sum_y_.get(), ao_bleed_sum_x_.get(),
                                                               ao_bleed_sum_y_.get(), ao_upsample_.get(), ao_inset_.get()})
        if (pass) graph_.add_pass(pass);
    graph_.add_pass(forward_.get());
    if (ao_history_) graph_.add_pass(ao_history_.get());
    if (forward_inset_) graph_.add_pass(forward_inset_.get());
    for (RenderPass* pass : std::initializer_list<RenderPass*>{shafts_.get(), shafts_sum_x_.get(), shafts_sum_y_.get(),
                                                               shafts_apply_.get(), shafts_apply_inset_.get()})
        if (pass) graph_.add_pass(pass);
    for (RenderPass* pass :
         std::initializer_list<RenderPass*>{dof_.get(), velocity_.get(), motion_tiles_.get(), motion_neighbours_.get(),
                                            motion_blur_.get(), motion_history_.get()})
        if (pass) graph_.add_pass(pass);
    if (luminance_) graph_.add_pass(luminance_.get());
    if (exposure_) graph_.add_pass(exposure_.get());
    for (RenderPass* pass : std::initializer_list<RenderPass*>{bloom_bright_.get(), bloom_blur_x_.get(),
                                                               bloom_blur_y_.get(), flare_.get()})
        if (pass) graph_.add_pass(pass);
    graph_.add_pass(composite_.get());
    if (composite_inset_) graph_.add_pass(composite_inset_.get());
    if (fxaa_) graph_.add_pass(fxaa_.get());
    if (fxaa_inset_) graph_.add_pass(fxaa_inset_.get());
    graph_.add_pass(panel_.get());
    graph_.add_output("panel");
    if (options.hdr_output) graph_.add_output(hdr_output_image());
    if (options.depth_output) graph_.add_output("depth");
    if (options.ao_output && ao_) graph_.add_output(kAoImage);
    if (options.display_output) graph_.add_output(display_image());
    if (exposure_) graph_.add_readback("exposure");
    if (options.work_counters) counters_ = std::make_unique<PassStatistics>(ctx, kMaxTimedPasses);
    uploaded_before_ = frame_->uploaded_bytes();

    VkCommandBufferAllocateInfo alloc{};

    alloc.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO;
    alloc.commandPool = ctx.command_pool();
    alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    alloc.commandBufferCount = 1;
    PX_VK(vkAllocateCommandBuffers(ctx.device(), &alloc, &cmd_));
    VkFenceCreateInfo fence_info{};
    fence_info.sType = VK_STRUCTURE_TYPE_FENCE_CREATE_INFO;
    PX_VK(vkCreateFence(ctx.device(), &fence_info, nullptr, &fence_));
    compile();
}

StereoRenderer::~StereoRenderer() {
    vkDeviceWaitIdle(ctx_.device());
    vkDestroyFence(ctx_.device(), fence_, nullptr);
    vkFreeCommandBuffers(ctx_.device(), ctx_.command_pool(), 1, &cmd_);
}

bool StereoRenderer::alpha_to_coverage() const {
    const bool masked = std::any_of(scene_.materials.begin(), scene_.materials.end(),
                                    [](const Material& m) { return m.alpha_mode == AlphaMode::Mask; });
    return samples_ > 1 && masked && scene_.antialiasing.alpha_to_coverage;
}

std::vector<SetupStep> StereoRenderer::setup_steps() const {
    std::vector<SetupStep> steps;
    if (const EnvironmentLighting* ibl = frame_->lighting())
        steps.push_back({"ibl", ibl->build_ms(), ibl->from_cache()});
    return steps;
}

void StereoRenderer::compile() {
    FrameExtents extents;
    extents.render_full = {hmd_.eye_resolution[0], hmd_.eye_resolution[1]};
    extents.panel = extents.render_full;
    extents.resolution_scale = options_.resolution_scale * periphery_scale();
    extents.panel_follows_scale = options_.panel_follows_scale;
    const bool direct = writes_display_directly();
    forward_->set_display_output(direct);
    composite_->set_bypassed(direct);
    vkDeviceWaitIdle(ctx_.device());
    graph_.compile(extents, options_.stereo, samples_);  // history images restart
    last_display_time_ns_.reset();
    reset_motion_history();
}

// The composite of a frame whose forward output nothing else reads only clamps and encodes
// it, a full-resolution read and write of the HDR image for what the forward pass can do
// as it shades (docs/rendering.md, "The display image from the forward pass"). So the forward
// pass writes the display image itself when no pass of the HDR chain or of the screen
// effects reads the HDR image (the light shafts and colour bleeding draw onto or read it),
// nobody reads it back (`--hdr`), no material blends (blending is linear in radiance), a
// pixel has one sample (the resolve averages linear values) and there is no foveated inset
// (its own forward and composite pair). Decided at every compile, since an MSAA change at run
// time switches the path.
bool StereoRenderer::writes_display_directly() const {
    if (!options_.display_from_forward || samples_ != 1 || foveation_ || options_.hdr_output) return false;
    if (scene_.effects.tonemap || bloom_bright_ || flare_ || !camera_blur_image_.empty() || shafts_ || ao_history_)
        return false;
    if (tone_map_input_ != kForwardColor) return false;
    return std::none_of(scene_.materials.begin(), scene_.materials.end(),
                        [](const Material& m) { return m.alpha_mode == AlphaMode::Blend; });
}

bool StereoRenderer::display_from_forward() const { return forward_->display_output(); }

uint32_t StereoRenderer::lens_mesh_cells() const {
    const auto* mesh = dynamic_cast<const LensMeshPass*>(panel_.get());
    return mesh ? mesh->cells() : 0;
}

void StereoRenderer::set_resolution_scale(float scale) {
    options_.resolution_scale = std::clamp(scale, 0.05f, 1.0f);
    graph_.set_resolution_scale(options_.resolution_scale * periphery_scale());
}

// Foveated rendering by an inset (docs/rendering.md, "Foveated rendering"): the forward
// pass and the composite run again on each eye's inset, a fixed-size sub-frustum at the
// full resolution; the lens-mesh pass blends it over the whole field. FXAA and MSAA run on
// it too (add_inset_post_filter; the graph's MSAA twins of the inset's images). The shafts,
// the obscurance, the glare (bloom, flare) and the camera blurs (depth of field, motion
// blur) run once on the periphery and the inset reads them (inset_composite_target).
void StereoRenderer::check_foveation_supported() const {
    if (!foveation_) return;
    const std::string where = scene_.name.empty() ? std::string("--foveation") : scene_.name + ": foveation";
    if (!options_.distortion || options_.distortion_path != DistortionPath::Mesh)
        throw InputError(where + ": needs the lens-mesh panel pass (--distortion mesh, distortion on)");
}

void StereoRenderer::add_inset_passes() {
    for (int e = 0; e < 2; ++e) insets_[size_t(e)] = inset_region(hmd_, e, foveation_->inset);
    // Both eyes' insets share one two-layer image: the eyes have the same resolution, so
    // their insets the same size (only their position and sub-frustum differ).
    const VkExtent2D size{insets_[0].width, insets_[0].height};
    inset_uniforms_ = std::make_unique<InsetUniforms>(ctx_);
    forward_inset_ = std::make_unique<ForwardPass>(
        ctx_, scene_, *scene_gpu_, *frame_, options_.forward_ablation,
        ForwardTarget{"forward_inset", kInsetColor, kInsetDepth, size, inset_uniforms_->buffer()});
    add_inset_ao(size);
    add_inset_shafts(size);
    composite_inset_ = std::make_unique<CompositePass>(ctx_, *frame_, kInsetColor,
                                                       scene_.effects.tonemap,
                                                       kDisplayColorFormat, inset_composite_glare(),
                                                       inset_composite_target(size));
    add_inset_post_filter(size);
}

// The glare (bloom, flare) is low-frequency over the whole field (σ and the sprites in
// degrees): computed once, on the periphery's images at periphery_scale × ¼ size (the
// forward pass's saving), and added by the inset's composite where its pixels lie in the
// field (docs/rendering.md, "Foveated rendering", "Glare on the inset"). Depth of field and
// motion blur likewise run once on the periphery (their half-size gathers); the inset's
// composite merges that blur at its pixels' field position, depth-aware by its own depth,
// with the radius in its own full-resolution pixels, and keeps its sharp pixel below ½ px
// of blur ("Depth of field and motion blur on the inset"). Only the periphery's composite
// writes the `--hdr` image.
CompositeGlare StereoRenderer::inset_composite_glare() const {
    CompositeGlare glare;
    glare.add = bloom_bright_ || flare_;
    glare.camera_blur = camera_blur_image_;
    return glare;
}

CompositeTarget StereoRenderer::inset_composite_target(VkExtent2D size) const {
    CompositeTarget target{"composite_inset", kInsetDisplay, size, std::nullopt};
    const bool blur = !camera_blur_image_.empty();
    if (bloom_bright_ || flare_ || blur)
        target.field = CompositeInsetField{inset_field_maps(), blur ? std::string(kInsetDepth) : std::string()};
    return target;
}

// FXAA is per pixel: a second instance filters the inset's display image at its fixed size
// (display_fxaa_inset), which the lens mesh then reads while the post filter is on.
void StereoRenderer::add_inset_post_filter(VkExtent2D size) {
    if (!fxaa_) return;
    fxaa_inset_ = std::make_unique<FxaaPass>(ctx_, *frame_, kInsetDisplay, FxaaTarget{"fxaa_inset", kInsetFxaa, size});
}

const char* StereoRenderer::inset_display_image() const {
    return post_filter_on_ && fxaa_inset_ ? kInsetFxaa : kInsetDisplay;
}

// With ambient obscurance the inset's forward pass reads the periphery's accessibility,
// resampled at its field position into an inset-sized image by ao_inset (before the inset's
// forward pass, so plain bilinear: the inset has no depth yet); with colour bleeding the
// periphery's bleeding image likewise (its history is the periphery's forward colour).
void StereoRenderer::add_inset_ao(VkExtent2D size) {
    if (!scene_.effects.ao) return;
    const bool bleeding = scene_.effects.ao->indirect == AoIndirect::Bleeding;
    ao_inset_ = std::make_unique<AoInsetPass>(ctx_, *frame_, size, inset_field_maps(), bleeding);
    forward_inset_->read_obscurance(*scene_.effects.ao, kAoInsetImage, kAoBleedingInsetImage);
}

// With a medium the inset gets its own shafts_apply: the extinction and the phase exact per
// inset pixel (its colour, its depth, its view ray), the lit transmittance the periphery's
// march, upsampled at the inset's field position depth-aware by the inset's depth.
void StereoRenderer::add_inset_shafts(VkExtent2D size) {
    if (!scene_.medium) return;
    ShaftsApplyInset inset{"shafts_apply_inset", kInsetDepth, size, inset_field_maps()};
    shafts_apply_inset_ = std::make_unique<ShaftsApplyPass>(ctx_, *frame_, scene_, kInsetColor, *scene_.medium,
                                                            scene_.effects.shafts.value_or(ShaftsEffect{}), inset);
}

// Where each eye's inset lies in the field, for the inset's passes that read the periphery's effects.
std::array<glm::vec4, 2> StereoRenderer::inset_field_maps() const {
    return {field_from_inset(insets_[0]), field_from_inset(insets_[1])};
}

// The inset's forward pass draws only the instances its sub-frustum sees (docs/rendering.md,
// "Foveated rendering"): a multiview scope draws one list for both eyes, culled to the
// frustum around both insets; the two-pass fallback culls each eye to its own inset. The
// culled list keeps the full list's order and shading rates, so the inset's pixels are the
// unculled ones.
void StereoRenderer::set_inset_draws(const DrawList& draws, const std::array<EyeView, 2>& eyes, const Pose& head,
                                     FrameStats& stats) {
    const auto count = [](const DrawList& d) { return uint32_t(d.opaque.size() + d.blended.size()); };
    if (!options_.inset_cull) {
        stats.inset_draws = {count(draws), count(draws)};
        forward_inset_->set_draws(draws);
        return;
    }
    const std::array<EyeView, 2> insets = inset_views(eyes, insets_);
    if (options_.stereo == StereoMode::Multiview) {
        DrawList list = cull_draw_list(draws, scene_, stereo_cull_frustum(insets, head));
        stats.inset_draws = {count(list), count(list)};
        forward_inset_->set_draws(std::move(list));
        return;
    }
    std::array<DrawList, 2> lists;
    for (size_t e = 0; e < 2; ++e) {
        lists[e] = cull_draw_list(draws, scene_, stereo_cull_frustum({insets[e], insets[e]}, head));
        stats.inset_draws[e] = count(lists[e]);
    }
    forward_inset_->set_eye_draws(std::move(lists));
}

ShadedPixels StereoRenderer::shaded_pixels(int eye) const {
    const VkExtent2D render = graph_.extents().render();
    ShadedPixels pixels;
    pixels.periphery = uint64_t(render.width) * render.height;
    if (foveation_) pixels.centre = uint64_t(insets_[size_t(eye)].width) * insets_[size_t(eye)].height;
    return pixels;
}

std::optional<std::array<uint32_t, kLensRegions>> StereoRenderer::lens_region_triangles() const {
    if (const auto* mesh = dynamic_cast<const LensMeshPass*>(panel_.get())) return mesh->region_triangles();
    return std::nullopt;
}

void StereoRenderer::set_stereo_mode(StereoMode mode) {
    if (mode == options_.stereo) return;
    options_.stereo = mode;
    compile();
}

void StereoRenderer::prepare_frame(const Pose& head, FrameStats& stats) {
    const auto eyes = eye_views(hmd_, head);
    DrawList draws = build_draw_list(scene_, stereo_cull_frustum(eyes, head), glm::vec3(head.position),
                                     options_.per_vertex_beyond, opaque_order(options_.forward_ablation));
    stats.draws = static_cast<uint32_t>(draws.opaque.size() + draws.blended.size());
    stats.culled = draws.culled;
    if (forward_inset_) set_inset_draws(draws, eyes, head, stats);
    if (ao_depth_) ao_depth_->set_draws(draws);
    forward_->set_draws(std::move(draws));
    update_shadows(eyes);
    update_spot_shadow();
    const FrameExtents& ext = graph_.extents();
    const VkExtent2D render = ext.render();
    if (dof_) dof_->set_eyes(eyes);
    if (motion_blur_) update_motion(eyes);
    else if (ao_history_) update_previous_view_projection(eyes);  // the bleeding's reprojection
    frame_->update(eyes, hmd_, options_.distortion, float(render.width) / ext.render_full.width,
                   float(render.height) / ext.render_full.height);
    if (inset_uniforms_) inset_uniforms_->update(frame_->data(), inset_views(eyes, insets_));
    rendered_pose_ = head;
}

void StereoRenderer::update_shadows(const std::array<EyeView, 2>& eyes) {
    const auto light = shadowed_light(scene_);
    if (!light) return;  // the uniform block's cascade count stays 0
    const CascadeSettings& settings = *cascades_;
    const glm::vec3 direction = scene_.lights[*light].direction;
    std::vector<std::vector<Cascade>> sets;
    if (options_.shadow_per_eye) {
        // The comparison variant: each eye's own set, fitted to its frustum alone.
        for (const EyeView& eye : eyes) sets.push_back(fit_cascades({eye, eye}, direction, settings));
    } else {
        // One cascade set for both eyes, fitted to the union of their frusta.
        sets.push_back(fit_cascades(eyes, direction, settings));
    }
    frame_->set_shadows(gpu_shadows(sets, settings, *light, scene_.lights[*light].shadow.strength));
}

void StereoRenderer::update_spot_shadow() {
    const auto light = shadowed_spot_light(scene_);
    if (!light) return;  // the uniform block's spot_shadow stays off
    // Fitted to the light and the scene only, so the one map serves both eyes.
    std::optional<SceneBox> box;
    if (SceneBox b; scene_bounds(scene_, b.lo, b.hi)) box = b;
    const Light& spot = scene_.lights[*light];
    const SpotShadowSettings settings = spot_shadow_settings(spot);
    frame_->set_spot_shadow(gpu_spot_shadow(fit_spot_shadow(spot, settings, box), settings, *light,
                                            spot.shadow.strength));
}

void StereoRenderer::submit(FramePhase phase, FrameStats& stats) {
    const auto cpu_start = std::chrono::steady_clock::now();
    PX_VK(vkResetCommandBuffer(cmd_, 0));
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    PX_VK(vkBeginCommandBuffer(cmd_, &begin));
    timer_.reset(cmd_);
    if (counters_) counters_->reset(cmd_);
    graph_.record(cmd_, timer_, phase, counters_.get());
    PX_VK(vkEndCommandBuffer(cmd_));
    stats.cpu_record_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpu_start).count();

    VkSubmitInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SUBMIT_INFO;
    info.commandBufferCount = 1;
    info.pCommandBuffers = &cmd_;
    PX_VK(vkResetFences(ctx_.device(), 1, &fence_));
    PX_VK(vkQueueSubmit(ctx_.queue(), 1, &info, fence_));
    PX_VK(vkWaitForFences(ctx_.device(), 1, &fence_, VK_TRUE, UINT64_MAX));
    for (const PassTime& p : timer_.read()) {
        stats.passes.push_back(p);
        stats.gpu_ms += p.gpu_ms;
    }
    if (counters_) stats.pass_counters = counters_->read();
    const uint64_t uploaded = frame_->uploaded_bytes() + (inset_uniforms_ ? inset_uniforms_->uploaded_bytes() : 0);
    stats.uploaded_bytes = uploaded - uploaded_before_;
    uploaded_before_ = uploaded;
    if (exposure_ && phase != FramePhase::Composite) {
        const std::vector<uint8_t> texel = graph_.readback("exposure");
        float values[2];
        std::memcpy(values, texel.data(), sizeof values);
        stats.exposure = Exposure{values[0], values[1]};
    }
}

// Depth of field and motion blur (sections 4.3, 4.4), only when the scene asks: half-size
// passes, each reading the image before it and depth; the composite merges the last one's
// image into the render-size HDR image (camera_blur_image_). The meter and the bloom read
// the render-size image before the blur (docs/rendering.md, "Depth of field and motion blur").
// An exposure longer than one refresh adds motion blur's history (the average of frames).
void StereoRenderer::add_camera_passes(const Scene& scene) {
    if (const auto& dof = scene.effects.dof) {
        dof_ = std::make_unique<DofPass>(ctx_, *frame_, tone_map_input_, *dof);
        camera_blur_image_ = kDofImage;
    }
    if (const auto& blur = scene.effects.motion_blur) {
        velocity_ = std::make_unique<VelocityPass>(ctx_, scene, *scene_gpu_, *frame_, blur->head_motion);
        motion_tiles_ = std::make_unique<MotionTilesPass>(ctx_, *frame_);
        motion_neighbours_ = std::make_unique<MotionNeighboursPass>(ctx_, *frame_);
        motion_blur_ = make_motion_blur(*blur);
        if (accumulates(*blur, hmd_.refresh_hz))
            motion_history_ = std::make_unique<MotionHistoryPass>(ctx_, *frame_, dof_ ? kDofImage : tone_map_input_,
                                                                  dof_ != nullptr);
        camera_blur_image_ = kMotionBlurImage;
    }
}

// After depth of field, reading its image; the input as add_camera_passes chose it.
std::unique_ptr<MotionBlurPass> StereoRenderer::make_motion_blur(const MotionBlurEffect& blur) const {
    return std::make_unique<MotionBlurPass>(ctx_, *frame_, dof_ ? kDofImage : tone_map_input_, blur, dof_ != nullptr,
                                            accumulates(blur, hmd_.refresh_hz));
}

// Ambient obscurance (section 4.6), only with effects.ao: the depth prepass, the obscurance
// (at the effect's fraction of the render size), with interleaving the depth-aware block
// sum, at ½ or ¼ the upsample; the forward pass reads the result (docs/rendering.md,
// "Ambient obscurance").
void StereoRenderer::add_ao_passes(const Scene& scene) {
    if (!scene.effects.ao) return;
    const AoEffect& ao = *scene.effects.ao;
    const bool bleeding = ao.indirect == AoIndirect::Bleeding;
    if (bleeding && ao.divisor > 1)
        throw InputError((scene.name.empty() ? std::string("scene") : scene.name) +
                         ": effects.ao: indirect \"bleeding\" runs at scale 1 only");
    ao_depth_ = std::make_unique<AoDepthPass>(ctx_, scene, *scene_gpu_, *frame_);
    ao_ = std::make_unique<AoPass>(ctx_, *frame_, ao);
    if (ao_block_sum(ao)) {
        BlockSumConfig config;
        config.block = ao.block;
        config.divisor = ao.divisor;
        config.far_m = kAoFarM;
        // Packed texels (ao_packed_texels) are summed by the depths they carry; below full size
        // the Y pass packs the estimate again for the upsample's one gather, at full size it
        // writes the (A, weight) forward reads. With bleeding (full size only) both images
        // are (value, weight) texels and the AO's weight divides the bleeding's sums.
        const bool packed = ao_packed_texels(ao);
        config.texels = !packed          ? BlockSumTexels::ValueWeight
                        : ao.divisor > 1 ? BlockSumTexels::Packed
                                         : BlockSumTexels::PackedToValueWeight;
        config.format = ao.divisor > 1 ? kAoPackedFormat : kAoFormat;
        config.depth = kAoDepthImage;
        const auto add_sum = [&](const std::string& prefix, const std::string& input, const std::string& output,
                                 std::unique_ptr<BlockSumPass>& x, std::unique_ptr<BlockSumPass>& y) {
            config.input = input;
            config.output = prefix + "_sum_x";
            const VkFormat output_format = config.format;
            if (packed) config.format = kPackedSumFormat;
            x = std::make_unique<BlockSumPass>(ctx_, *frame_, config.output, config, BlockSumPass::Axis::X);
            config.input = config.output;
            config.output = output;
            config.format = output_format;
            y = std::make_unique<BlockSumPass>(ctx_, *frame_, prefix + "_sum_y", config, BlockSumPass::Axis::Y);
        };
        add_sum("ao", kAoSamplesImage, ao_sum_output(ao), ao_sum_x_, ao_sum_y_);
        config.format = kAoBleedingFormat;
        if (bleeding) add_sum("ao_bleed", kAoBleedSamplesImage, kAoBleedingImage, ao_bleed_sum_x_, ao_bleed_sum_y_);
    }
    if (ao.divisor > 1) ao_upsample_ = std::make_unique<AoUpsamplePass>(ctx_, *frame_, ao);
    if (bleeding) ao_history_ = std::make_unique<AoHistoryPass>(ctx_, *frame_, kForwardColor);
    forward_->read_obscurance(ao);
}

// Light shafts (section 4.5), only with a medium: the march (at the effect's fraction of
// the render size), with interleaving the two block-sum passes, and the merge, drawn onto
// the forward colour before every later pass of the chain reads it (docs/rendering.md,
// "Light shafts"). effects.shafts only tunes them.
void StereoRenderer::add_shafts_passes(const Scene& scene) {
    if (!scene.medium) return;
    const Medium& medium = *scene.medium;
    const ShaftsEffect shafts = scene.effects.shafts.value_or(ShaftsEffect{});
    const bool block_sum = shafts_block_sum(shafts);
    shafts_ = std::make_unique<ShaftsPass>(ctx_, *frame_, scene, medium, shafts,
                                           block_sum ? kShaftsMarchImage : kShaftsLightImage);
    if (block_sum) {
        BlockSumConfig config;
        config.block = shafts.block;
        config.divisor = shafts.divisor;
        config.far_m = medium.far_m;
        config.texels = BlockSumTexels::Packed;
        config.format = kPackedSumFormat;
        config.input = kShaftsMarchImage;
        config.output = "shafts_sum_x";
        shafts_sum_x_ = std::make_unique<BlockSumPass>(ctx_, *frame_, "shafts_sum_x", config, BlockSumPass::Axis::X);
        config.input = config.output;
        config.output = kShaftsLightImage;
        config.format = kShaftsLightFormat;
        shafts_sum_y_ = std::make_unique<BlockSumPass>(ctx_, *frame_, "shafts_sum_y", config, BlockSumPass::Axis::Y);
    }
    shafts_apply_ = std::make_unique<ShaftsApplyPass>(ctx_, *frame_, scene, tone_map_input_, medium, shafts);
}

// Motion blur's history (docs/rendering.md, "Depth of field and motion blur"): the
// previous frame's per-eye view-projections and instance transforms. The instances whose transform changed are the
// velocity pass's draws; on a first frame (no history) nothing moved.
void StereoRenderer::update_motion(const std::array<EyeView, 2>& eyes) {
    update_previous_view_projection(eyes);
    std::vector<MovedInstance> moved;
    if (previous_world_.size() == scene_.instances.size())
        for (size_t i = 0; i < previous_world_.size(); ++i)
            if (scene_.instances[i].world != previous_world_[i]) moved.push_back({int(i), previous_world_[i]});
    motion_blur_->set_moved(!moved.empty());
    motion_tiles_->set_moved(!moved.empty());
    velocity_->set_moved(std::move(moved));
    previous_world_.resize(scene_.instances.size());
    for (size_t i = 0; i < previous_world_.size(); ++i) previous_world_[i] = scene_.instances[i].world;
}

// The previous frame's view-projections into the frame uniforms (this frame's own on a
// first frame), then this frame's kept for the next: motion blur's and the AO bleeding's.
void StereoRenderer::update_previous_view_projection(const std::array<EyeView, 2>& eyes) {
    std::array<glm::mat4, 2> current;
    for (size_t e = 0; e < 2; ++e) current[e] = eyes[e].projection * eyes[e].view;
    frame_->set_previous_view_projection(previous_view_projection_.value_or(current));
    previous_view_projection_ = current;
}

void StereoRenderer::reset_motion_history() {
    previous_view_projection_.reset();
    previous_world_.clear();
}

// Bloom and lens flare (section 4.2), only when the scene asks: their passes write the
// ¼-size glare image the composite adds.
void StereoRenderer::add_glare_passes(const Scene& scene) {
    if (const auto& bloom = scene.effects.bloom) {
        bloom_standin_ = std::make_unique<vk::Image>(make_sampled_standin(ctx_));
        bloom_bright_ = std::make_unique<BloomBrightPass>(ctx_, *frame_, tone_map_input_, *bloom, scene.effects.tonemap,
                                                          bloom_standin_->view());
        bloom_blur_x_ = std::make_unique<BloomBlurPass>(ctx_, *frame_, *bloom, BloomBlurPass::Axis::X);
        bloom_blur_y_ = std::make_unique<BloomBlurPass>(ctx_, *frame_, *bloom, BloomBlurPass::Axis::Y);
    }
    if (scene.effects.flare)
        if (const std::optional<FlareLight> light = flare_light(scene))
            flare_ = std::make_unique<FlarePass>(ctx_, *frame_, *scene.effects.flare, *light, bloom_bright_ != nullptr);
}

// Bloom's passes at ¼ × ¼ against a fullscreen pass of that size with their fetches:
// bloom_bright reads its 4×4 block (16 texelFetches, which the bound prices as bilinear
// fetches, dearer on lavapipe, so a ratio below 1 is possible), a blur one bilinear fetch
// per tap.
// The flare draws 7 sprites, no fullscreen pass: it has no bound construction.
void StereoRenderer::add_bloom_roofline_work(RooflineWork& work) const {
    const auto& bloom = scene_.effects.bloom;
    if (!bloom_bright_ || !bloom) return;
    const VkExtent2D quarter = fraction_of(work.render, kBloomDivisor);
    FetchMix bright, blur;
    add_fetches(bright, kHdrColorFormat, kBloomDivisor * kBloomDivisor);
    add_fetches(blur, kGlareFormat, uint32_t(bloom->taps));
    work.passes.push_back({"bloom_bright", quarter, kGlareFormat, bright, false});
    work.passes.push_back({"bloom_blur_x", quarter, kGlareFormat, blur, false});
    work.passes.push_back({"bloom_blur_y", quarter, kGlareFormat, blur, false});
}

const char* StereoRenderer::display_image() const { return post_filter_on_ ? kFxaaImage : "display_color"; }

void StereoRenderer::set_msaa(uint32_t samples) {
    const std::vector<uint32_t> counts = supported_sample_counts(ctx_);
    if (std::find(counts.begin(), counts.end(), samples) == counts.end())
        throw std::logic_error("set_msaa: " + std::to_string(samples) + " samples per pixel are not supported");
    pending_samples_ = samples;
}

PostFilter StereoRenderer::post_filter() const { return post_filter_on_ ? PostFilter::Fxaa : PostFilter::None; }

void StereoRenderer::set_post_filter(PostFilter post) {
    const bool on = post == PostFilter::Fxaa;
    if (on == post_filter_on_) return;
    if (on && !fxaa_) throw std::logic_error("set_post_filter: the scene asked for no post filter");
    if (options_.display_output) throw std::logic_error("set_post_filter: the display image is read back");
    pending_post_filter_on_ = on;
}

void StereoRenderer::set_periphery_scale(float scale) {
    if (!foveation_) throw std::logic_error("set_periphery_scale: the frames are not foveated");
    if (!(scale >= kMinPeripheryScale && scale <= kMaxPeripheryScale))
        throw std::logic_error("set_periphery_scale: " + std::to_string(scale) + " is outside the scene file's bounds");
    pending_periphery_scale_ = scale;
}

void StereoRenderer::set_inset(float inset) {
    if (!foveation_) throw std::logic_error("set_inset: the frames are not foveated");
    if (!(inset >= kMinFoveationInset && inset <= kMaxFoveationInset))
        throw std::logic_error("set_inset: " + std::to_string(inset) + " is outside the scene file's bounds");
    pending_inset_ = inset;
}

// The periphery's scale is the graph's render scale (the governor's × the periphery's),
// which the graph changes without new images; a new inset size is new inset images (the
// passes' fixed extents), a new sub-frustum and new lens-mesh regions.
bool StereoRenderer::apply_foveation_changes() {
    const std::optional<float> periphery = std::exchange(pending_periphery_scale_, std::nullopt);
    const std::optional<float> inset = std::exchange(pending_inset_, std::nullopt);
    if (periphery && *periphery != foveation_->periphery_scale) {
        foveation_->periphery_scale = *periphery;
        graph_.set_resolution_scale(options_.resolution_scale * periphery_scale());
    }
    if (!inset || *inset == foveation_->inset) return false;
    foveation_->inset = *inset;
    for (int e = 0; e < 2; ++e) insets_[size_t(e)] = inset_region(hmd_, e, foveation_->inset);
    const VkExtent2D size{insets_[0].width, insets_[0].height};
    forward_inset_->set_fixed_extent(size);
    composite_inset_->set_fixed_extent(size);
    composite_inset_->set_field_from_inset(inset_field_maps());
    if (shafts_apply_inset_) shafts_apply_inset_->set_inset(size, inset_field_maps());
    if (ao_inset_) ao_inset_->set_inset(size, inset_field_maps());
    if (fxaa_inset_) fxaa_inset_->set_fixed_extent(size);
    static_cast<LensMeshPass&>(*panel_).set_inset_map({insets_[0].uv_from_field, insets_[1].uv_from_field});
    return true;
}

// Between frames only: a frame whose scene half ran on the old graph composites on it too.
void StereoRenderer::apply_antialiasing_changes() {
    bool changed = foveation_ && apply_foveation_changes();
    if (pending_samples_ && *pending_samples_ != samples_) {
        samples_ = *pending_samples_;
        changed = true;
    }
    if (pending_post_filter_on_ && *pending_post_filter_on_ != post_filter_on_) {
        post_filter_on_ = *pending_post_filter_on_;
        panel_->set_input(display_image());  // the graph culls the filter nobody reads
        if (foveation_) static_cast<LensMeshPass&>(*panel_).set_inset_image(inset_display_image());
        changed = true;
    }
    pending_samples_.reset();
    pending_post_filter_on_.reset();
    if (apply_effect_sample_changes()) changed = true;
    if (apply_shadow_resolution_change()) changed = true;
    if (apply_ibl_level_change()) changed = true;
    if (changed) compile();
}

const char* StereoRenderer::hdr_output_image() const {
    return bloom_bright_ || flare_ || !camera_blur_image_.empty() ? kHdrEffectsImage : tone_map_input_.c_str();
}

double StereoRenderer::time_jump_s() const {
    const auto& tonemap = scene_.effects.tonemap;
    if (!tonemap) return kDefaultTimeJumpS;
    return 5.0 * std::max(tonemap->adaptation.dark_to_bright_s, tonemap->adaptation.bright_to_dark_s);
}

void StereoRenderer::advance_time(std::optional<int64_t> display_time_ns) {
    FrameTime time;
    const bool first = !display_time_ns || !last_display_time_ns_;
    if (!first) time.dt_s = double(*display_time_ns - *last_display_time_ns_) * 1e-9;
    // A jump back or a long pause: what the history images hold no longer leads to this
    // frame, so they restart (the eye adapts at once, as on the first frame).
    if (first || time.dt_s < 0.0 || time.dt_s > time_jump_s()) {
        graph_.reset_history();
        reset_motion_history();
        time.dt_s = 0.0;
    }
    if (motion_blur_) motion_blur_->set_frame_interval(time.dt_s);
    last_display_time_ns_ = display_time_ns;
    if (exposure_) exposure_->set_frame_time(time);
}

FrameStats StereoRenderer::draw(const Pose& head, FramePhase phase) {
    FrameStats stats;
    const auto start = std::chrono::steady_clock::now();
    prepare_frame(head, stats);
    stats.cpu_record_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    submit(phase, stats);
    for (const ForwardPass* pass : {forward_.get(), forward_inset_.get()}) {
        if (!pass) continue;
        stats.draw_calls += pass->recorded().draw_calls;
        stats.descriptor_binds += pass->recorded().descriptor_binds;
        stats.pipeline_binds += pass->recorded().pipeline_binds;
    }
    return stats;
}

FrameStats StereoRenderer::render(const Pose& head, std::optional<int64_t> display_time_ns) {
    apply_antialiasing_changes();
    advance_time(display_time_ns);
    return draw(head, FramePhase::All);
}

FrameStats StereoRenderer::render_scene(const Pose& render_pose, std::optional<int64_t> display_time_ns) {
    apply_antialiasing_changes();
    advance_time(display_time_ns);
    return draw(render_pose, FramePhase::Scene);
}

FrameStats StereoRenderer::composite(const Pose& display_pose) {
    FrameStats stats;
    frame_->set_timewarp(rendered_pose_.orientation, display_pose.orientation);
    submit(FramePhase::Composite, stats);
    return stats;
}

RooflineWork StereoRenderer::roofline_work(const Pose& head) const {
    RooflineWork work;
    const auto eyes = eye_views(hmd_, head);
    const DrawList draws = build_draw_list(scene_, stereo_cull_frustum(eyes, head), glm::vec3(head.position),
                                           options_.per_vertex_beyond);
    for (const auto* items : {&draws.opaque, &draws.blended})
        for (const DrawItem& item : *items) {
            const Instance& inst = scene_.instances[item.instance];
            const Primitive& prim = scene_.primitives[inst.primitive];
            for (uint32_t i = 0; i + 2 < prim.index_count; i += 3) {
                std::array<glm::vec3, 3> corner;
                for (uint32_t c = 0; c < 3; ++c) {
                    const Vertex& v = scene_.vertices[prim.vertex_offset + scene_.indices[prim.first_index + i + c]];
                    corner[c] = glm::vec3(inst.world * glm::vec4(v.position, 1.0f));
                }
                work.triangles.positions.insert(work.triangles.positions.end(), corner.begin(), corner.end());
                // Drawn without culling: in the probe (which culls back faces) both windings.
                if (item.double_sided) work.triangles.positions.insert(work.triangles.positions.end(), corner.rbegin(), corner.rend());
            }
        }
    for (size_t e = 0; e < 2; ++e) work.view_projection[e] = eyes[e].projection * eyes[e].view;
    const FrameExtents& ext = graph_.extents();
    work.render = ext.render();
    const std::vector<std::string> names = graph_.pass_names();
    auto runs = [&](const char* pass) { return std::find(names.begin(), names.end(), pass) != names.end(); };
    if (runs("forward"))
        work.passes.push_back({"forward", work.render, forward_->display_output() ? kDisplayColorFormat : kHdrColorFormat,
                               forward_->fetches_per_pixel(draws), true});
    if (runs("composite")) {
        FetchMix one;
        add_fetches(one, kHdrColorFormat, 1);
        if (bloom_bright_ || flare_) add_fetches(one, kGlareFormat, 1);  // the glare, bilinear
        if (!camera_blur_image_.empty()) {  // the depth-aware upsampling: 4 texels, 4 + 1 depths
            add_fetches(one, kHdrColorFormat, 4);
            add_fetches(one, kDepthFormat, 5);
        }
        work.passes.push_back({"composite", work.render, kDisplayColorFormat, one, false});
    }
    // The meter reads its 4×4 block of the HDR image (texelFetches) into a ¼-size texel.
    if (runs("luminance")) {
        FetchMix block;
        add_fetches(block, kHdrColorFormat, kLuminanceDivisor * kLuminanceDivisor);
        work.passes.push_back({"luminance", fraction_of(work.render, kLuminanceDivisor), kLogLuminanceFormat, block, false});
    }
    add_bloom_roofline_work(work);
    // The camera effects at half size: every sample reads colour and depth (DoF) or colour
    // (motion blur, after its centre's depth and velocity), all texelFetches; the bound
    // assumes every texel loops (in-focus and still texels return after the centre).
    const VkExtent2D half = fraction_of(work.render, kCameraBlurDivisor);
    if (const auto& dof = scene_.effects.dof; dof && runs("dof")) {
        FetchMix fetches;
        add_fetches(fetches, kHdrColorFormat, uint32_t(dof->samples) + 1);
        add_fetches(fetches, kDepthFormat, uint32_t(dof->samples) + 1);
        work.passes.push_back({"dof", half, kHdrColorFormat, fetches, false});
    }
    if (const auto& blur = scene_.effects.motion_blur; blur && runs("motion_blur")) {
        FetchMix fetches;
        add_fetches(fetches, kHdrColorFormat, uint32_t(blur->samples) + 1);
        add_fetches(fetches, kDepthFormat, 1);
        add_fetches(fetches, kObjectVelocityFormat, 1);
        add_fetches(fetches, kMotionTileFormat, 1);
        if (motion_history_) add_fetches(fetches, kHdrColorFormat, 4);  // the history, bilinear
        work.passes.push_back({"motion_blur", half, kHdrColorFormat, fetches, false});
        // The dilation's tiles (one fetch per render pixel) and neighbourhoods (3 × 3 tiles).
        const VkExtent2D tiles = fraction_of(work.render, kMotionTile);
        FetchMix tile_fetches, neighbour_fetches;
        add_fetches(tile_fetches, kObjectVelocityFormat, kMotionTile * kMotionTile);
        add_fetches(neighbour_fetches, kMotionTileFormat, 9);
        if (runs("motion_tiles")) work.passes.push_back({"motion_tiles", tiles, kMotionTileFormat, tile_fetches, false});
        if (runs("motion_neighbours"))
            work.passes.push_back({"motion_neighbours", tiles, kMotionTileFormat, neighbour_fetches, false});
        if (runs("motion_history")) {
            FetchMix history_fetches;
            add_fetches(history_fetches, kHdrColorFormat, 2);
            work.passes.push_back({"motion_history", half, kHdrColorFormat, history_fetches, false});
        }
    }
    // The panel pass, per-pixel (`distortion`) or lens mesh (`lens_mesh`), against the same
    // bound: a fullscreen pass at panel size with one fetch per pixel, three (one per
    // channel) when the lens has chromatic aberration to undo (the mesh shades fewer pixels).
    for (const char* panel_pass : {"distortion", "lens_mesh"}) {
        if (!runs(panel_pass)) continue;
        const auto& chroma = hmd_.distortion.chroma;
        const bool per_channel = options_.distortion && !(chroma[0] == chroma[1] && chroma[1] == chroma[2]);
        FetchMix fetches;
        add_fetches(fetches, kDisplayColorFormat, per_channel ? 3 : 1);
        work.passes.push_back({panel_pass, ext.panel_rendered(), kPanelFormat, fetches, false});
    }
    return work;
}

StereoImages StereoRenderer::read_back() {
    StereoImages images;
    const FrameExtents& ext = graph_.extents();
    const VkExtent2D panel = ext.panel_rendered();
    images.panel_width = panel.width;
    images.panel_height = panel.height;
    for (uint32_t eye = 0; eye < 2; ++eye) images.panel[eye] = read_layer(ctx_, graph_.image("panel"), eye, panel, 4);
    const VkExtent2D render = ext.render();
    images.hdr_width = render.width;  // of every render-resolution image: hdr, depth, display
    images.hdr_height = render.height;
    if (options_.hdr_output) {
        for (uint32_t eye = 0; eye < 2; ++eye)
            images.hdr[eye] = halves_to_floats(read_layer(ctx_, graph_.image(hdr_output_image()), eye, render, 8));
    }
    if (options_.display_output)
        for (uint32_t eye = 0; eye < 2; ++eye)
            images.display[eye] = read_layer(ctx_, graph_.image(display_image()), eye, render, 4);
    if (options_.ao_output && ao_) {
        for (uint32_t eye = 0; eye < 2; ++eye) {
            const std::vector<float> pairs = halves_to_floats(read_layer(ctx_, graph_.image(kAoImage), eye, render, 4));
            images.ao[eye].resize(pairs.size() / 2);
            for (size_t i = 0; i < images.ao[eye].size(); ++i)
                images.ao[eye][i] = pairs[2 * i + 1] > 0.0f ? pairs[2 * i] / pairs[2 * i + 1] : 1.0f;
        }
    }
    if (options_.depth_output) {
        for (uint32_t eye = 0; eye < 2; ++eye) {
            const std::vector<uint8_t> bytes = read_layer(ctx_, graph_.image("depth"), eye, render, 4);
            images.depth[eye].resize(bytes.size() / 4);
            std::memcpy(images.depth[eye].data(), bytes.data(), bytes.size());
        }
    }
    return images;
}

}  // namespace parallax
