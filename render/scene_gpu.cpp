#include "render/scene_gpu.hpp"

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <stdexcept>

namespace parallax {
namespace {

VkSamplerAddressMode address_mode(WrapMode mode) {
    switch (mode) {
        case WrapMode::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
        case WrapMode::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
        case WrapMode::Repeat: break;
    }
    return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

VkFilter filter(FilterMode mode) { return mode == FilterMode::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR; }

GpuMaterial to_gpu(const Material& m) {
    GpuMaterial g{};
    g.base_color = m.base_color_factor;
    g.emissive_alpha_cutoff = glm::vec4(m.emissive_factor, m.alpha_cutoff);
    g.params = glm::vec4(m.metallic_factor, m.roughness_factor, m.normal_scale, m.occlusion_strength);
    g.textures0 = glm::ivec4(m.base_color_texture, m.metallic_roughness_texture, m.normal_texture, m.occlusion_texture);
    g.textures1 = glm::ivec4(m.emissive_texture, static_cast<int>(m.alpha_mode), m.specular_aa ? 1 : 0, 0);
    g.model = glm::vec4(gpu_shading_model(m), m.shininess, m.ior, m.smoothness);
    g.specular = glm::vec4(m.model == ShadingModel::Pbs ? m.reflectivity : m.specular, 0.0f);
    return g;
}

}  // namespace

float gpu_shading_model(const Material& m) {
    switch (m.model) {
        case ShadingModel::MetallicRoughness: return 0.0f;
        case ShadingModel::Pbs: return 1.0f;
        case ShadingModel::LambertPhong: return 2.0f;
        case ShadingModel::Mirror: return 3.0f;
        case ShadingModel::Refraction: return m.two_interfaces ? 5.0f : 4.0f;
    }
    return 0.0f;
}

uint32_t shading_model_mask(const std::vector<Material>& materials) {
    uint32_t mask = 0;
    for (const Material& m : materials) mask |= 1u << uint32_t(gpu_shading_model(m));
    return mask;
}

SceneGpu::SceneGpu(vk::VulkanContext& ctx, const Scene& scene) : materials_(scene.materials) {
    materials_.push_back(Material{});  // glTF default: white, metallic 1, roughness 1
    materials_.back().name = "default";
    // One uniform block per material, each at an offset the device can bind: a fragment
    // then reads its material as uniform data, not as a storage buffer indexed per lane.
    const VkDeviceSize align = std::max<VkDeviceSize>(ctx.properties().limits.minUniformBufferOffsetAlignment, 16);
    const VkDeviceSize stride = (sizeof(GpuMaterial) + align - 1) / align * align;
    std::vector<std::byte> gpu_materials(materials_.size() * stride);
    for (size_t i = 0; i < materials_.size(); ++i) {
        const GpuMaterial g = to_gpu(materials_[i]);
        std::memcpy(gpu_materials.data() + i * stride, &g, sizeof g);
    }

    vertices_ = vk::upload_buffer(ctx, scene.vertices.data(), scene.vertices.size() * sizeof(Vertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    indices_ = vk::upload_buffer(ctx, scene.indices.data(), scene.indices.size() * sizeof(uint32_t),
                                 VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    material_buffer_ = vk::upload_buffer(ctx, gpu_materials.data(), gpu_materials.size(),
                                         VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);

    VkDevice device = ctx.device();
    const uint8_t white[4] = {255, 255, 255, 255};
    fallback_image_ = vk::upload_image(ctx, VK_FORMAT_R8G8B8A8_UNORM, 1, 1, white, 4);
    fallback_sampler_ = vk::make_sampler(device, VK_FILTER_NEAREST, VK_FILTER_NEAREST,
                                         VK_SAMPLER_ADDRESS_MODE_REPEAT, VK_SAMPLER_ADDRESS_MODE_REPEAT);
    for (const Texture& t : scene.textures) {
        if (t.image < 0 || t.image >= static_cast<int>(scene.images.size()))
            throw std::logic_error("scene texture refers to a missing image");
        const TextureImage& img = scene.images[t.image];
        // Every texture is mipmapped and sampled trilinearly whatever its glTF minFilter
        // (which picks only the filter within a level): minified textures must not alias.
        images_.push_back(vk::upload_image(ctx, t.srgb ? VK_FORMAT_R8G8B8A8_SRGB : VK_FORMAT_R8G8B8A8_UNORM,
                                           img.width, img.height, img.rgba8.data(), img.rgba8.size(),
                                           vk::Mips::Full));
        samplers_.push_back(vk::make_sampler(device, filter(t.mag_filter), filter(t.min_filter),
                                             address_mode(t.wrap_s), address_mode(t.wrap_t), VK_LOD_CLAMP_NONE));
    }

    const vk::DescriptorBinding bindings[] = {
        {0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},           {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
        {2, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}, {3, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
        {4, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}, {5, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1},
    };
    set_layout_ = vk::make_set_layout(device, bindings);
    const auto set_count = static_cast<uint32_t>(materials_.size());
    pool_ = vk::make_descriptor_pool(device, bindings, set_count);
    for (const Material& m : materials_) {
        VkDescriptorSet set = vk::allocate_set(device, pool_, set_layout_);
        vk::write_buffer_descriptor(device, set, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, material_buffer_.get(),
                                    sizeof(GpuMaterial), sets_.size() * stride);
        const int textures[5] = {m.base_color_texture, m.metallic_roughness_texture, m.normal_texture,
                                 m.occlusion_texture, m.emissive_texture};
        for (uint32_t slot = 0; slot < 5; ++slot) {
            const int t = textures[slot];
            const bool real = t >= 0 && t < static_cast<int>(images_.size());
            vk::write_image_descriptor(device, set, slot + 1, 0, real ? images_[t].view() : fallback_image_.view(),
                                       real ? samplers_[t].get() : fallback_sampler_.get());
        }
        sets_.push_back(set);
    }
}

uint32_t SceneGpu::material_index(int material) const {
    if (material < 0 || material >= static_cast<int>(materials_.size()) - 1)
        return static_cast<uint32_t>(materials_.size() - 1);
    return static_cast<uint32_t>(material);
}

}  // namespace parallax
