#include "render/passes/flare_pass.hpp"

#include "render/flare_sprites.hpp"
#include "render/passes/bloom_pass.hpp"
#include "shaders/flare.frag.spv.h"
#include "shaders/flare.vert.spv.h"

namespace parallax {
namespace {

constexpr uint32_t kSprites = 7;  // shaders/flare.glsl kFlareSprites

struct FlarePush {
    uint32_t eye_base;
    float intensity;
    uint32_t render_extent[2];
    glm::vec4 toward_light;
    glm::vec4 radiance;
};

vk::Image upload_sprites(vk::VulkanContext& ctx) {
    const SpriteAtlas atlas = make_flare_sprite_atlas();
    return vk::upload_image(ctx, VK_FORMAT_R8G8B8A8_UNORM, atlas.width, atlas.height, atlas.rgba.data(),
                            atlas.rgba.size());
}

}  // namespace

std::optional<FlareLight> flare_light(const Scene& scene) {
    std::optional<FlareLight> best;
    float best_luminance = 0.0f;
    for (const Light& light : scene.lights) {
        if (light.type != Light::Type::Directional) continue;
        const glm::vec3 radiance = light.color * light.intensity;
        const float luminance = glm::dot(radiance, glm::vec3(0.176f, 0.812f, 0.010f));
        if (best && luminance <= best_luminance) continue;
        best = FlareLight{-glm::normalize(light.direction), radiance};
        best_luminance = luminance;
    }
    return best;
}

FlarePass::FlarePass(vk::VulkanContext& ctx, const FrameResources& frame, const FlareEffect& flare,
                     const FlareLight& light, bool onto_bloom)
    : ctx_(ctx), flare_(flare), light_(light), onto_bloom_(onto_bloom), sprites_(upload_sprites(ctx)) {
    VkDevice device = ctx.device();
    // The depth format has no linear filtering: nearest in every respect, mips included.
    depth_sampler_ = vk::make_sampler(device, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f, VK_SAMPLER_MIPMAP_MODE_NEAREST);
    const vk::DescriptorBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
        {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
    };
    set_layout_ = vk::make_set_layout(device, bindings);
    pool_ = vk::make_descriptor_pool(device, bindings, 1);
    set_ = vk::allocate_set(device, pool_, set_layout_);
    vk::write_buffer_descriptor(device, set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, frame.uniforms(),
                                sizeof(FrameUniforms));
    vk::write_image_descriptor(device, set_, 2, 0, sprites_.view(), frame.linear_clamp_sampler());
    const VkDescriptorSetLayout sets[] = {set_layout_};
    layout_ = vk::make_pipeline_layout(device, sets, sizeof(FlarePush));
}

PassIO FlarePass::declare() const {
    PassIO io;
    io.sampled = {"depth"};
    std::optional<std::array<float, 4>> clear;
    if (!onto_bloom_) clear = std::array<float, 4>{0, 0, 0, 0};
    io.color.push_back({kGlareImage, glare_image_desc(), clear});
    return io;
}

void FlarePass::prepare(const PassSetup& setup) {
    vk::write_image_descriptor(ctx_.device(), set_, 1, 0, setup.sampled.at("depth"), depth_sampler_);
    if (setup.view_mask == view_mask_ && pipeline_) return;
    view_mask_ = setup.view_mask;
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = flare_vert_spv;
    desc.fragment_spirv = flare_frag_spv;
    desc.layout = layout_;
    desc.color_formats = setup.color_formats;
    desc.view_mask = setup.view_mask;
    desc.additive_blend = true;
    pipeline_ = vk::make_graphics_pipeline(ctx_.device(), desc);
}

void FlarePass::record(const PassContext& ctx) {
    const FlarePush push{ctx.eye_base, flare_.intensity, {ctx.render.width, ctx.render.height},
                         glm::vec4(light_.toward, 0.0f), glm::vec4(light_.radiance, 0.0f)};
    vkCmdBindPipeline(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
    vkCmdBindDescriptorSets(ctx.cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
    vkCmdSetCullMode(ctx.cmd, VK_CULL_MODE_NONE);
    vkCmdPushConstants(ctx.cmd, layout_, vk::kGraphicsStages, 0, sizeof push, &push);
    vkCmdDraw(ctx.cmd, 6, kSprites, 0, 0);
}

}  // namespace parallax
