#include "render/passes/forward_pass.hpp"

#include <algorithm>
#include <cstddef>
#include <stdexcept>
#include <utility>

#include "render/ibl/environment_lighting.hpp"
#include "render/passes/ao_pass.hpp"
#include "render/passes/shadow_pass.hpp"
#include "render/passes/spot_shadow_pass.hpp"
#include "render/vk/check.hpp"

#include "shaders/forward.frag.spv.h"
#include "shaders/forward.vert.spv.h"
#include "shaders/forward_sky.frag.spv.h"
#include "shaders/fullscreen.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `Draw` in shaders/draw.glsl.
struct ForwardPushConstants {
    glm::mat4 model;
    glm::vec4 normal_matrix[3];
    uint32_t eye_base;
    uint32_t flags;  // DRAW_* in shaders/draw.glsl
    uint32_t pad[2];  // the material is not here: its descriptor set holds its block
};
constexpr uint32_t kDrawDoubleSided = 2;
static_assert(sizeof(ForwardPushConstants) == 128);

// Nearest in every dimension, mip mode included: the shader compares each tap itself (manual
// PCF), so it needs the raw stored depths (and the spot map's D32 has no linear-filter feature).
vk::Handle<VkSampler> make_shadow_sampler(VkDevice device) {
    VkSamplerCreateInfo info{};
    info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
    info.magFilter = VK_FILTER_NEAREST;
    info.minFilter = VK_FILTER_NEAREST;
    info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
    info.addressModeU = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    VkSampler sampler;
    PX_VK(vkCreateSampler(device, &info, nullptr, &sampler));
    return vk::Handle<VkSampler>(sampler, [device](VkSampler s) { vkDestroySampler(device, s, nullptr); });
}

// MATERIAL_MODEL and MATERIAL_ALPHA_MODE unset: the shader takes the material table's.
constexpr uint32_t kFromTable = 0xFFFFFFFFu;

// Bit k: the material has texture slot k (MATERIAL_TEXTURES in shaders/material.glsl).
uint32_t material_textures(const Material& m) {
    uint32_t bits = 0;
    const int slots[] = {m.base_color_texture, m.metallic_roughness_texture, m.normal_texture, m.occlusion_texture,
                         m.emissive_texture};
    for (uint32_t k = 0; k < 5; ++k)
        if (slots[k] >= 0) bits |= 1u << k;
    return bits;
}

}  // namespace

ForwardPass::ForwardPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                         uint32_t ablation, ForwardTarget target)
    : ctx_(ctx), scene_(scene), gpu_(gpu), frame_(frame), ablation_(ablation), target_(std::move(target)) {
    VkDevice device = ctx.device();
    const vk::DescriptorBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // irradiance cube
        {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // pre-filtered specular cube
        {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // split-sum BRDF table
        {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // shadow cascades (depth array)
        {6, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // spot-light shadow map (depth 2D)
        {7, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // Phong pre-convolved cube
        {8, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // ambient obscurance (ao_pass.hpp)
        {9, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},  // its colour bleeding
    };
    frame_layout_ = vk::make_set_layout(device, bindings);
    pool_ = vk::make_descriptor_pool(device, bindings, 1);
    frame_set_ = vk::allocate_set(device, pool_, frame_layout_);
    vk::write_buffer_descriptor(device, frame_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER,
                                target_.uniforms != VK_NULL_HANDLE ? target_.uniforms : frame.uniforms(),
                                sizeof(FrameUniforms));
    vk::write_image_descriptor(device, frame_set_, 1, 0, frame.environment_view(), frame.environment_sampler());
    vk::write_image_descriptor(device, frame_set_, 2, 0, frame.irradiance_view(), frame.ibl_sampler());
    vk::write_image_descriptor(device, frame_set_, 3, 0, frame.prefiltered_view(), frame.ibl_sampler());
    vk::write_image_descriptor(device, frame_set_, 4, 0, frame.brdf_lut_view(), frame.ibl_sampler());
    vk::write_image_descriptor(device, frame_set_, 7, 0, frame.phong_view(), frame.ibl_sampler());
    shadow_sampler_ = make_shadow_sampler(device);
    shadowed_ = shadowed_light(scene).has_value();
    spot_shadowed_ = shadowed_spot_light(scene).has_value();
    if (!shadowed_) shadow_standin_ = make_shadow_standin(5, 2);
    if (!spot_shadowed_) spot_shadow_standin_ = make_shadow_standin(6, 1);
    ao_standin_ = make_shadow_standin(8, 2);
    bleeding_standin_ = make_shadow_standin(9, 2);
    const VkDescriptorSetLayout sets[] = {frame_layout_, gpu.set_layout()};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(ForwardPushConstants));
}

vk::Image ForwardPass::make_shadow_standin(uint32_t binding, uint32_t layers) {
    // Never sampled (that map's light index is unset) but the layout has the binding: a
    // cleared image with the map's view type keeps the descriptor valid without its pass.
    vk::Image standin(ctx_, vk::ImageInfo{VK_FORMAT_R16G16B16A16_SFLOAT, {1, 1}, layers, 1,
                                          VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    const VkClearColorValue far{{1.0f, 1.0f, 1.0f, 1.0f}};
    vk::clear_to_readable(ctx_, standin.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers}, far);
    vk::write_image_descriptor(ctx_.device(), frame_set_, binding, 0, standin.view(), shadow_sampler_);
    return standin;
}

PassIO ForwardPass::declare() const {
    PassIO io;
    if (shadowed_) io.sampled.push_back(kShadowMapImage);
    if (spot_shadowed_) io.sampled.push_back(kSpotShadowMapImage);
    if (ao_) io.sampled.push_back(ao_image_);
    if (ao_ && ao_->indirect == AoIndirect::Bleeding) io.sampled.push_back(bleeding_image_);
    if (display_output_)
        io.color.push_back({kDisplayColorImage, {kDisplayColorFormat, SizeClass::Render, 2, target_.fixed_extent},
                            std::array<float, 4>{0, 0, 0, 1}});
    else
        io.color.push_back({target_.color, {kHdrColorFormat, SizeClass::Render, 2, target_.fixed_extent},
                            std::array<float, 4>{0, 0, 0, 1}});
    // reverse-Z: far = 0
    io.depth = DepthWrite{target_.depth, {kDepthFormat, SizeClass::Render, 2, target_.fixed_extent}, 0.0f};
    return io;
}

void ForwardPass::prepare(const PassSetup& setup) {
    write_graph_images(setup);
    if (setup.view_mask == view_mask_ && setup.samples == samples_ && ibl_level_ == pipeline_ibl_level_ &&
        display_output_ == pipeline_display_output_)
        return;
    if (display_output_ && setup.samples != VK_SAMPLE_COUNT_1_BIT)
        throw std::logic_error("forward pass: the display image is not written multisampled");
    view_mask_ = setup.view_mask;
    samples_ = setup.samples;
    pipeline_ibl_level_ = ibl_level_;
    pipeline_display_output_ = display_output_;
    vk::GraphicsPipelineDesc desc = geometry_pipeline_desc(setup);
    build_material_pipelines(desc, setup.samples != VK_SAMPLE_COUNT_1_BIT);
    build_sky_pipeline(desc, setup.samples != VK_SAMPLE_COUNT_1_BIT);
}

void ForwardPass::write_graph_images(const PassSetup& setup) {
    // The graph's images are new after every compile (the renderer waits idle first).
    VkDevice device = ctx_.device();
    if (shadowed_) vk::write_image_descriptor(device, frame_set_, 5, 0, setup.sampled.at(kShadowMapImage), shadow_sampler_);
    if (spot_shadowed_)
        vk::write_image_descriptor(device, frame_set_, 6, 0, setup.sampled.at(kSpotShadowMapImage), shadow_sampler_);
    if (ao_) vk::write_image_descriptor(device, frame_set_, 8, 0, setup.sampled.at(ao_image_), shadow_sampler_);
    if (ao_ && ao_->indirect == AoIndirect::Bleeding)
        vk::write_image_descriptor(device, frame_set_, 9, 0, setup.sampled.at(bleeding_image_), shadow_sampler_);
}

vk::GraphicsPipelineDesc ForwardPass::geometry_pipeline_desc(const PassSetup& setup) const {
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = forward_vert_spv;
    desc.fragment_spirv = forward_frag_spv;
    desc.layout = layout_;
    desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {
        {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)},
        {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, normal)},
        {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(Vertex, tangent)},
        {3, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(Vertex, uv)},
    };
    desc.color_formats = setup.color_formats;
    desc.depth_format = setup.depth_format;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_GREATER;
    desc.view_mask = setup.view_mask;
    desc.samples = setup.samples;  // the frame's MSAA count: the graph multisamples geometry passes
    return desc;
}

// By constant_id: 0 SCENE_HAS_CASCADES and 1 SCENE_HAS_SPOT_SHADOW (no shadow code without
// the maps, shaders/shadow_sampling.glsl), 2 SCENE_SHADING_MODELS (only the models the
// materials use), 3 SCENE_HAS_ALPHA_MASK (no discard without a masked material: depth can be
// tested before shading), 5 FORWARD_ABLATION (measurement only; all in shaders/material.glsl),
// 4 SCENE_LIGHT_COUNT (shaders/shading.glsl: a constant light loop, the count
// FrameResources::set_lights writes), 6 ALPHA_TO_COVERAGE (masked materials' alpha becomes
// sample coverage: only with MSAA), 7 SPECULAR_AA (the scene's antialiasing.specular; per
// material on top), 8 SCENE_HAS_AO and 9 AO_INDIRECT (ambient obscurance and its indirect
// light, forward.frag), 10 IBL_LEVEL (the environment lighting's cost level, brdf.glsl),
// 11 MATERIAL_TEXTURES (the texture slots the material has), 12 MATERIAL_MODEL and 13
// MATERIAL_ALPHA_MODE (shaders/material.glsl), 14 SCENE_LIGHT_TYPES (each light's type,
// shaders/shading.glsl), 15 SHADED_PER_VERTEX (Gouraud: forward.vert lights the vertices,
// forward.frag interpolates; without it neither stage holds the other's code), 16
// ENVIRONMENT_KIND and 17 ENVIRONMENT_LAYOUT (shaders/environment_kind.glsl: the sky's
// kind and map layout, and no image-based lighting in a material's shader without an
// environment), 18 DISPLAY_ENCODED (set_display_output: the display image written here).
// ShaderVariant holds the ones a material variant fixes (2, 3, 7, 11–13, and 6 through the
// mask); 15 is the draw's shading rate; the rest are the scene's.
std::vector<uint32_t> ForwardPass::specialization(const ShaderVariant& v, bool multisampled, bool per_vertex) const {
    const bool alpha_to_coverage = v.mask && scene_.antialiasing.alpha_to_coverage && multisampled;
    return {uint32_t(shadowed_), uint32_t(spot_shadowed_), v.models, uint32_t(v.mask), light_count(), ablation_,
            uint32_t(alpha_to_coverage), uint32_t(v.specular_aa), uint32_t(ao_.has_value()),
            ao_ ? uint32_t(ao_->indirect) : 0u,  // AoIndirect: 0 none, 1 cheap, 2 bleeding
            ibl_level_, v.textures, v.model, v.alpha_mode, light_types(), uint32_t(per_vertex),
            // 16 ENVIRONMENT_KIND, 17 ENVIRONMENT_LAYOUT (shaders/environment_kind.glsl)
            uint32_t(scene_.environment.kind), scene_.environment.is_cube_map() ? 1u : 0u,
            uint32_t(display_output_)};  // 18 DISPLAY_ENCODED (shaders/forward_output.glsl)
}

// SCENE_LIGHT_COUNT (constant 4): the lights FrameResources::set_lights writes.
uint32_t ForwardPass::light_count() const {
    return static_cast<uint32_t>(std::min<size_t>(scene_.lights.size(), kMaxLights));
}

// SCENE_LIGHT_TYPES (constant 14, shaders/shading.glsl): 2 bits per light, in the order
// FrameResources::set_lights writes them; the lights beyond the count keep "from table".
static_assert(kMaxLights * 2 <= 16, "SCENE_LIGHT_TYPES holds 2 bits per light in 16");
uint32_t ForwardPass::light_types() const {
    uint32_t bits = 0xFFFFu;
    for (uint32_t i = 0; i < light_count(); ++i) {
        bits &= ~(3u << (2 * i));
        bits |= uint32_t(scene_.lights[i].type) << (2 * i);
    }
    return bits;
}

// The sky's and the ablations' shader: every model and texture slot the scene uses, read
// from the material table.
ForwardPass::ShaderVariant ForwardPass::scene_wide_variant() const {
    const bool alpha_mask = std::any_of(gpu_.materials().begin(), gpu_.materials().end(),
                                        [](const Material& m) { return m.alpha_mode == AlphaMode::Mask; });
    return {shading_model_mask(gpu_.materials()), alpha_mask, scene_.antialiasing.specular, 31u, kFromTable,
            kFromTable};
}

ForwardPass::ShaderVariant ForwardPass::material_variant(const Material& m) const {
    const auto model = uint32_t(gpu_shading_model(m));
    return {1u << model, m.alpha_mode == AlphaMode::Mask, scene_.antialiasing.specular && m.specular_aa,
            material_textures(m), model, uint32_t(m.alpha_mode)};
}

void ForwardPass::build_material_pipelines(vk::GraphicsPipelineDesc desc, bool multisampled) {
    VkDevice device = ctx_.device();
    variants_.clear();
    for (auto* pipelines : {&opaque_, &blended_})
        for (std::vector<VkPipeline>& rate : *pipelines) rate.assign(gpu_.materials().size(), VK_NULL_HANDLE);
    const auto pipeline_for = [&](std::vector<uint32_t> constants, bool blended) {
        constants.push_back(uint32_t(blended));  // the key only: the shader has no constant 19
        vk::Handle<VkPipeline>& pipeline = variants_[constants];
        if (!pipeline) {
            constants.pop_back();
            desc.specialization = constants;
            desc.alpha_to_coverage = !blended && constants[6] != 0;  // opaque materials write alpha 1: full coverage
            desc.depth_write = !blended;
            desc.alpha_blend = blended;
            pipeline = vk::make_graphics_pipeline(device, desc);
        }
        return pipeline.get();
    };
    for (uint32_t i : used_materials()) {
        const Material& m = gpu_.materials()[i];
        // The ablations measure the scene-wide shader as it was before the variants.
        // Both shading rates: the governor's shading-rate knob moves instances between
        // them from frame to frame (DrawItem::per_vertex), so neither may be built late.
        for (const bool per_vertex : {false, true}) {
            const std::vector<uint32_t> constants =
                specialization(ablation_ != 0 ? scene_wide_variant() : material_variant(m), multisampled, per_vertex);
            if (m.alpha_mode == AlphaMode::Blend) blended_[per_vertex][i] = pipeline_for(constants, true);
            else opaque_[per_vertex][i] = pipeline_for(constants, false);
        }
    }
}

void ForwardPass::build_sky_pipeline(vk::GraphicsPipelineDesc desc, bool multisampled) {
    desc.specialization = specialization(scene_wide_variant(), multisampled);
    desc.alpha_to_coverage = false;
    desc.depth_write = false;
    desc.vertex_spirv = fullscreen_vert_spv;
    desc.fragment_spirv = forward_sky_frag_spv;
    FullscreenQuad::describe(desc);
    desc.alpha_blend = false;
    desc.depth_compare = VK_COMPARE_OP_GREATER_OR_EQUAL;  // only where depth is still the cleared far value
    sky_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

FetchMix ForwardPass::fetches_per_pixel(const DrawList& draws) const {
    // Mirrors forward.frag, brdf.glsl environment_reflected and shadow_sampling.glsl.
    constexpr VkFormat kMaterialTexture = VK_FORMAT_R8G8B8A8_UNORM;  // RGBA8 / sRGB, trilinear
    const bool environment = scene_.environment.kind != Environment::Kind::None;
    // shadow_sampling.glsl reads the (2r + 1)² PCF texels 2×2 per textureGather.
    auto pcf_gathers = [](int radius) { return uint32_t((radius + 1) * (radius + 1)); };
    FetchMix most;
    for (const auto* items : {&draws.opaque, &draws.blended})
        for (const DrawItem& item : *items) {
            const Material& m = gpu_.materials()[gpu_.material_index(scene_.primitives[scene_.instances[item.instance].primitive].material)];
            FetchMix mix;
            for (int texture : {m.base_color_texture, m.metallic_roughness_texture, m.normal_texture,
                                m.occlusion_texture, m.emissive_texture})
                if (texture >= 0) add_fetches(mix, kMaterialTexture, 2);
            if (!item.per_vertex) {
                if (environment) {
                    switch (m.model) {
                        case ShadingModel::MetallicRoughness:
                        case ShadingModel::Pbs:  // irradiance, BRDF table, pre-filtered (trilinear)
                            add_fetches(mix, kIblCubeFormat, 1);
                            if (ibl_level_ == 0) add_fetches(mix, kIblLutFormat, 1);
                            add_fetches(mix, kIblCubeFormat, ibl_level_ >= 2 ? 1 : 2);  // or the irradiance at r
                            break;
                        case ShadingModel::LambertPhong: add_fetches(mix, kIblCubeFormat, 3); break;  // irradiance, Phong (trilinear)
                        case ShadingModel::Mirror: add_fetches(mix, kIblCubeFormat, 2); break;  // irradiance, mirror
                        case ShadingModel::Refraction: add_fetches(mix, kIblCubeFormat, 3); break;  // irradiance, two directions
                    }
                }
                if (const auto light = shadowed_light(scene_))
                    add_fetches(mix, kCascadeShadowFormat, pcf_gathers(cascade_settings(scene_.lights[*light]).pcf_radius));
                if (const auto light = shadowed_spot_light(scene_))
                    add_fetches(mix, kSpotShadowFormat, pcf_gathers(spot_shadow_settings(scene_.lights[*light]).pcf_radius));
            }
            if (mix.total() > most.total()) most = mix;
        }
    return most;
}

std::vector<uint32_t> ForwardPass::used_materials() const {
    std::vector<uint32_t> used;
    for (const Primitive& prim : scene_.primitives) used.push_back(gpu_.material_index(prim.material));
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    return used;
}

void ForwardPass::draw_items(const PassContext& ctx, const std::vector<DrawItem>& items,
                             const MaterialPipelines& pipelines) {
    uint32_t bound_material = ~0u;
    VkPipeline bound_pipeline = VK_NULL_HANDLE;
    for (const DrawItem& item : items) {
        const Instance& inst = scene_.instances[item.instance];
        const Primitive& prim = scene_.primitives[inst.primitive];
        ForwardPushConstants pc{};
        pc.model = inst.world;
        glm::mat3 normal = glm::transpose(glm::inverse(glm::mat3(inst.world)));
        for (int r = 0; r < 3; ++r) pc.normal_matrix[r] = glm::vec4(normal[0][r], normal[1][r], normal[2][r], 0.0f);
        const uint32_t material = gpu_.material_index(prim.material);
        pc.eye_base = ctx.eye_base;
        pc.flags = item.double_sided ? kDrawDoubleSided : 0;
        const VkPipeline pipeline = pipelines[item.per_vertex].at(material);
        if (pipeline != bound_pipeline) {  // consecutive draws of one variant share it
            bound_pipeline = pipeline;
            vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, bound_pipeline);
            ++recorded_.pipeline_binds;
        }
        if (material != bound_material) {
            VkDescriptorSet set = gpu_.material_set(material);
            vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &set, 0, nullptr);
            ++recorded_.descriptor_binds;
            bound_material = material;
        }
        vkCmdSetCullMode(ctx.cmd, item.double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(pc), &pc);
        vkCmdDrawIndexed(ctx.cmd, prim.index_count, 1, prim.first_index, prim.vertex_offset, 0);
        ++recorded_.draw_calls;
    }
}

void ForwardPass::bind_scene_geometry(VkCommandBuffer cmd) const {
    const VkDeviceSize offset = 0;
    const VkBuffer vertices = gpu_.vertices();
    vkCmdBindVertexBuffers(cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(cmd, gpu_.indices(), 0, VK_INDEX_TYPE_UINT32);
}

void ForwardPass::record(const PassContext& ctx) {
    const DrawList& draws = draws_[view_mask_ == 0 ? std::min<uint32_t>(ctx.eye_base, 1) : 0];
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_, 0, nullptr);
    ++recorded_.descriptor_binds;
    if (!draws.opaque.empty()) {
        bind_scene_geometry(ctx.cmd);
        draw_items(ctx, draws.opaque, opaque_);
    }
    // Background before blended geometry, so transparent surfaces blend over the sky.
    ForwardPushConstants pc{};
    pc.eye_base = ctx.eye_base;
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, sky_);
    ++recorded_.pipeline_binds;
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(pc), &pc);
    frame_.fullscreen_quad().draw(ctx.cmd);
    ++recorded_.draw_calls;
    if (!draws.blended.empty()) {
        bind_scene_geometry(ctx.cmd);  // the sky's quad took vertex binding 0
        draw_items(ctx, draws.blended, blended_);
    }
}

}  // namespace parallax
