#pragma once
// A scene uploaded to the device: one vertex and one index pool, the material table
// (a storage buffer indexed per draw), and one descriptor set per material holding its
// five textures (lavapipe has no dynamic indexing of sampler arrays).
#include <vector>

#include "render/scene/scene.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax {

// std430 mirror of `Material` in shaders/material.glsl.
struct GpuMaterial {
    glm::vec4 base_color;
    glm::vec4 emissive_alpha_cutoff;
    glm::vec4 params;     // metallic, roughness, normal scale, occlusion strength
    glm::ivec4 textures0;  // base colour, metallic-roughness, normal, occlusion
    glm::ivec4 textures1;  // emissive, alpha mode
    glm::vec4 model;      // x shading model (gpu_shading_model), y shininess, z ior, w smoothness
    glm::vec4 specular;   // rgb: reflectivity (Pbs) or specular colour (LambertPhong)
};

// The shader's model ids (MODEL_* in shaders/material.glsl).
float gpu_shading_model(const Material& m);
// Bit k set when some material uses shader model k: the forward shaders are specialised
// to those models (SCENE_SHADING_MODELS in shaders/material.glsl).
uint32_t shading_model_mask(const std::vector<Material>& materials);

class SceneGpu {
public:
    SceneGpu(vk::VulkanContext& ctx, const Scene& scene);

    VkBuffer vertices() const { return vertices_.get(); }
    VkBuffer indices() const { return indices_.get(); }
    VkDescriptorSetLayout set_layout() const { return set_layout_; }
    // The set of the material the shader indexes with material_index().
    VkDescriptorSet material_set(uint32_t material_index) const { return sets_[material_index]; }
    // Material index the shader uses for a primitive (-1 maps to the glTF default material).
    uint32_t material_index(int material) const;
    const std::vector<Material>& materials() const { return materials_; }

private:
    std::vector<Material> materials_;  // scene materials + the default one, last
    vk::Buffer vertices_;
    vk::Buffer indices_;
    vk::Buffer material_buffer_;
    std::vector<vk::Image> images_;
    std::vector<vk::Handle<VkSampler>> samplers_;
    vk::Image fallback_image_;
    vk::Handle<VkSampler> fallback_sampler_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    std::vector<VkDescriptorSet> sets_;
};

}  // namespace parallax
