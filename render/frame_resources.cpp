#include "render/frame_resources.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {
namespace {

// Relative solid angle of a pixel in row y / column x, up to a constant factor.
double latlong_weight(const HdrImage& map, uint32_t, uint32_t y) {
    return std::cos(M_PI * (0.5 - (y + 0.5) / map.height));
}
// OpenEXR's cube puts face pixel centres at face coordinates −1 … 1 (docs/formats.md):
// dω/dA = (1 + a² + b²)^−3/2 there.
double cube_weight(const HdrImage& map, uint32_t x, uint32_t y) {
    const uint32_t n = map.width;
    const double scale = n > 1 ? 2.0 / (n - 1) : 0.0;
    const double a = x * scale - 1.0, b = (y % n) * scale - 1.0;
    return std::pow(1.0 + a * a + b * b, -1.5);
}

}  // namespace

glm::vec3 mean_radiance(const HdrImage& map) {
    glm::dvec3 sum(0.0);
    double weight = 0.0;
    const auto pixel_weight = map.layout == MapLayout::Cube ? cube_weight : latlong_weight;
    for (uint32_t y = 0; y < map.height; ++y) {
        for (uint32_t x = 0; x < map.width; ++x) {
            const double w = pixel_weight(map, x, y);
            const float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
            sum += w * glm::dvec3(p[0], p[1], p[2]);
            weight += w;
        }
    }
    return weight > 0.0 ? glm::vec3(sum / weight) : glm::vec3(0.0f);
}

FrameResources::FrameResources(vk::VulkanContext& ctx, const Scene& scene, const IblSettings& ibl)
    : fullscreen_quad_(ctx) {
    uniforms_ = vk::Buffer(ctx, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::HostVisible);
    VkDevice device = ctx.device();
    linear_clamp_ = vk::make_sampler(device, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                     VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    nearest_clamp_ = vk::make_sampler(device, VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                      VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, 0.0f, VK_SAMPLER_MIPMAP_MODE_NEAREST);
    // Trilinear with every mip reachable: the pre-filtered cube's levels are roughness steps.
    ibl_sampler_ = vk::make_sampler(device, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_LOD_CLAMP_NONE);
    environment_sampler_ = vk::make_sampler(device, VK_FILTER_LINEAR, VK_FILTER_LINEAR,
                                            VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    const Environment& env = scene.environment;
    if (env.kind == Environment::Kind::Map && env.map.width > 0) {
        environment_ = vk::upload_image(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, env.map.width, env.map.height,
                                        env.map.rgba.data(), env.map.rgba.size() * sizeof(float));
    } else {
        const float black[4] = {0, 0, 0, 1};
        environment_ = vk::upload_image(ctx, VK_FORMAT_R32G32B32A32_SFLOAT, 1, 1, black, sizeof(black));
    }
    set_environment(scene);
    set_lights(scene);
    if (env.kind == Environment::Kind::None) {
        make_standins(ctx);
        return;
    }
    // The precomputation reads the environment's parameters from the uniform block.
    write_uniforms();
    IblSettings settings = ibl;
    // Model only what the scene needs: the Phong chain only for Lambert + Phong materials.
    settings.phong_chain = std::any_of(scene.materials.begin(), scene.materials.end(),
                                       [](const Material& m) { return m.model == ShadingModel::LambertPhong; });
    lighting_ = std::make_unique<EnvironmentLighting>(ctx, env, uniforms_.get(), environment_.view(),
                                                      environment_sampler_, settings);
}

void FrameResources::make_standins(vk::VulkanContext& ctx) {
    standin_cube_ = vk::Cubemap(ctx, VK_FORMAT_R16G16B16A16_SFLOAT, 1, 1,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT);
    standin_lut_ = vk::Image(ctx, vk::ImageInfo{VK_FORMAT_R16G16B16A16_SFLOAT, {1, 1}, 1, 1,
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    const VkClearColorValue black{};
    vk::clear_to_readable(ctx, standin_cube_.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6}, black);
    vk::clear_to_readable(ctx, standin_lut_.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1}, black);
}

VkImageView FrameResources::irradiance_view() const {
    return lighting_ ? lighting_->irradiance_view() : standin_cube_.cube_view();
}
VkImageView FrameResources::phong_view() const {
    return lighting_ ? lighting_->phong_view() : standin_cube_.cube_view();
}
VkImageView FrameResources::prefiltered_view() const {
    return lighting_ ? lighting_->prefiltered_view() : standin_cube_.cube_view();
}
VkImageView FrameResources::brdf_lut_view() const {
    return lighting_ ? lighting_->brdf_lut_view() : standin_lut_.view();
}

void FrameResources::set_environment(const Scene& scene) {
    const Environment& env = scene.environment;
    // `ambient` is the environment's mean radiance: for a constant environment it is the
    // radiance environment.glsl returns; for the others it is informational only, since
    // shading reads the pre-convolved cubes (docs/rendering.md, "Image-based lighting").
    glm::vec3 ambient(0.0f);
    switch (env.kind) {
        case Environment::Kind::Constant: ambient = env.constant * env.intensity; break;
        case Environment::Kind::Map: ambient = mean_radiance(env.map) * env.intensity; break;
        case Environment::Kind::AnalyticSky: ambient = glm::vec3(0.33f, 0.40f, 0.52f) * env.intensity; break;
        case Environment::Kind::None: break;
    }
    data_.ambient = glm::vec4(ambient, 0.0f);
    data_.background = glm::vec4(scene.background, static_cast<float>(env.kind));
    const float layout = env.is_cube_map() ? 1.0f : 0.0f;
    data_.environment = glm::vec4(env.intensity, layout, 0.0f, 0.0f);
    data_.sun_direction = glm::vec4(glm::normalize(env.sun_direction), 0.0f);
}

void FrameResources::set_lights(const Scene& scene) {
    uint32_t count = 0;
    for (const Light& light : scene.lights) {
        if (count == kMaxLights) break;
        GpuLight& g = data_.lights[count++];
        g.position_type = glm::vec4(light.position, static_cast<float>(light.type));
        g.direction_range = glm::vec4(glm::normalize(light.direction), light.range);
        g.color_intensity = glm::vec4(light.color, light.intensity);
        float cos_outer = std::cos(light.outer_cone), cos_inner = std::cos(light.inner_cone);
        g.cone = glm::vec4(cos_outer, 1.0f / std::max(cos_inner - cos_outer, 1e-4f), 0.0f, 0.0f);
    }
    data_.counts = glm::uvec4(count, 0, 0, 0);
}

void FrameResources::update(const std::array<EyeView, 2>& eyes, const HmdProfile& hmd, bool distortion,
                            float uv_scale_x, float uv_scale_y) {
    for (int i = 0; i < 2; ++i) {
        GpuEye& g = data_.eyes[i];
        g.view = eyes[i].view;
        g.projection = eyes[i].projection;
        g.view_projection = eyes[i].projection * eyes[i].view;
        g.inverse_view_projection = glm::inverse(g.view_projection);
        g.position = glm::vec4(eyes[i].position, 1.0f);
        const EyeFov& f = eyes[i].fov;
        g.tan_fov = glm::vec4(std::tan(f.angle_left), std::tan(f.angle_right), std::tan(f.angle_up),
                              std::tan(f.angle_down));
    }
    data_.render_scale = glm::vec4(uv_scale_x, uv_scale_y, 0.0f, 0.0f);
    data_.distortion = glm::vec4(hmd.distortion.k1, hmd.distortion.k2, distortion ? 1.0f : 0.0f, 0.0f);
    data_.chroma = glm::vec4(hmd.distortion.chroma[0], hmd.distortion.chroma[1], hmd.distortion.chroma[2], 0.0f);
    data_.timewarp[0] = data_.timewarp[1] = glm::mat4(1.0f);
    write_uniforms();
}

void FrameResources::set_timewarp(const glm::dquat& rendered, const glm::dquat& displayed) {
    // Both eyes share the head's orientation, so one rotation serves both: a direction in
    // the displayed eye frame, taken to world, then into the rendered eye frame.
    const glm::mat4 warp = glm::mat4(glm::mat3_cast(glm::quat(glm::inverse(rendered) * displayed)));
    data_.timewarp[0] = data_.timewarp[1] = warp;
    write_uniforms();
}

void FrameResources::write_uniforms() {
    uniforms_.write(&data_, sizeof(data_));
    uploaded_bytes_ += sizeof(data_);
}

}  // namespace parallax
