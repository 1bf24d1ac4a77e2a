#include "render/passes/shadow_pass.hpp"

#include <algorithm>
#include <cstddef>

#include "shaders/shadow.frag.spv.h"
#include "shaders/shadow.vert.spv.h"

namespace parallax {
namespace {

// Mirrors `ShadowDraw` in shaders/shadow.vert.
struct ShadowPushConstants {
    glm::mat4 model;
    uint32_t cascade;
    uint32_t pad[3];
};
static_assert(sizeof(ShadowPushConstants) == 80);

}  // namespace

std::optional<size_t> shadowed_light(const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size() && i < kMaxLights; ++i)
        if (scene.lights[i].type == Light::Type::Directional && scene.lights[i].shadow.enabled) return i;
    return std::nullopt;
}

CascadeSettings cascade_settings(const Light& light) {
    CascadeSettings s;
    s.cascades = std::clamp(light.shadow.cascades, 1, kMaxCascades);
    s.resolution = uint32_t(std::max(1, light.shadow.resolution));
    s.lambda = light.shadow.split_lambda;
    s.blend_band = light.shadow.blend_band;
    s.distance = light.shadow.distance;
    s.depth_bias = light.shadow.depth_bias;
    s.normal_offset = light.shadow.normal_offset;
    s.pcf_radius = light.shadow.pcf_radius;
    return s;
}

GpuShadows gpu_shadows(const std::vector<std::vector<Cascade>>& sets, const CascadeSettings& settings, size_t light,
                       float strength) {
    GpuShadows g{};
    if (sets.empty()) return g;
    const size_t set_count = std::min<size_t>(sets.size(), 2);
    const size_t count = std::min<size_t>(sets[0].size(), kMaxShadowCascades);
    for (size_t s = 0; s < 2; ++s) {
        // A shared set fills both slots, so per-set lookups never read zeros.
        const std::vector<Cascade>& cascades = sets[std::min(s, set_count - 1)];
        for (size_t i = 0; i < count && i < cascades.size(); ++i) {
            const Cascade& c = cascades[i];
            if (s < set_count) g.cascades[s * count + i] = c.view_projection;
            g.split_far[i] = c.split_far;
            g.texel[s][i] = c.texel;
            // Orthographic: clip z = (distance along the light) / (back + radius) (fit_cascade).
            g.depth_per_metre[s][i] = 1.0f / (2.0f * c.radius + std::max(0.0f, settings.caster_distance));
        }
    }
    g.sets = glm::vec4(float(set_count), 0.0f, 0.0f, 0.0f);
    g.params = glm::vec4(float(count), float(light), std::clamp(strength, 0.0f, 1.0f), settings.blend_band);
    g.filtering = glm::vec4(settings.depth_bias, settings.normal_offset, float(settings.pcf_radius), float(settings.resolution));
    return g;
}

ShadowPass::ShadowPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                       const CascadeSettings& settings, int cascade_sets)
    : ctx_(ctx), scene_(scene), gpu_(gpu), settings_(settings), sets_(std::clamp(cascade_sets, 1, 2)) {
    for (size_t i = 0; i < scene.instances.size(); ++i) {
        const Primitive& prim = scene.primitives[scene.instances[i].primitive];
        const bool blended = prim.material >= 0 && scene.materials[prim.material].alpha_mode == AlphaMode::Blend;
        if (!blended) casters_.push_back(int(i));
    }
    VkDevice device = ctx.device();
    const vk::DescriptorBinding bindings[] = {{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}};
    frame_layout_ = vk::make_set_layout(device, bindings);
    pool_ = vk::make_descriptor_pool(device, bindings, 1);
    frame_set_ = vk::allocate_set(device, pool_, frame_layout_);
    vk::write_buffer_descriptor(device, frame_set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.uniforms(),
                                sizeof(FrameUniforms));
    const VkDescriptorSetLayout sets[] = {frame_layout_};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(ShadowPushConstants));
}

PassIO ShadowPass::declare() const {
    PassIO io;
    // At least two layers: a one-layer image would get a 2D view, and forward samples a 2D
    // array. The extra layer is only cleared (record() draws nothing into it).
    GraphImageDesc desc{kShadowFormat, SizeClass::Render, uint32_t(std::max(settings_.cascades * sets_, 2)),
                        VkExtent2D{settings_.resolution, settings_.resolution}};
    io.depth = DepthWrite{kShadowMapImage, desc, 1.0f};  // standard depth: far = 1
    io.per_view = false;
    return io;
}

void ShadowPass::prepare(const PassSetup& setup) {
    if (pipeline_) return;  // view mask is always 0: nothing depends on the stereo mode
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = shadow_vert_spv;
    desc.fragment_spirv = shadow_frag_spv;
    desc.layout = layout_;
    desc.vertex_bindings = {{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(Vertex, position)}};
    desc.depth_format = setup.depth_format;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_LESS_OR_EQUAL;
    desc.view_mask = 0;
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void ShadowPass::record(const PassContext& ctx) {
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frame_set_, 0, nullptr);
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    // No face culling: closed and open meshes alike cast, whatever the winding.
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    if (casters_.empty() || int(ctx.eye_base) >= settings_.cascades * sets_) return;
    VkDeviceSize offset = 0;
    VkBuffer vertices = gpu_.vertices();
    vkCmdBindVertexBuffers(ctx.cmd, 0, 1, &vertices, &offset);
    vkCmdBindIndexBuffer(ctx.cmd, gpu_.indices(), 0, VK_INDEX_TYPE_UINT32);
    for (int index : casters_) {
        const Instance& inst = scene_.instances[index];
        const Primitive& prim = scene_.primitives[inst.primitive];
        ShadowPushConstants pc{};
        pc.model = inst.world;
        pc.cascade = ctx.eye_base;  // the layer being rendered (PassIO::per_view = false) = its matrix
        vkCmdPushConstants(ctx.cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                           sizeof(pc), &pc);
        vkCmdDrawIndexed(ctx.cmd, prim.index_count, 1, prim.first_index, prim.vertex_offset, 0);
    }
}

}  // namespace parallax
