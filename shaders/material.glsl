// The material table and textures of one draw (render/scene_gpu.cpp writes them).
struct Material {
    vec4 base_color;
    vec4 emissive_alpha_cutoff;   // rgb emissive, a alpha cutoff
    vec4 params;                  // x metallic, y roughness, z normal scale, w occlusion strength
    ivec4 textures0;              // base colour, metallic-roughness, normal, occlusion
    ivec4 textures1;              // x emissive, y alpha mode (0 opaque, 1 mask, 2 blend)
    vec4 model;                   // x shading model (MODEL_*), y shininess, z ior, w smoothness
    vec4 specular;                // rgb: reflectivity (PBS) or specular colour (Lambert + Phong)
};

// Shading models (render/scene_gpu.cpp gpu_shading_model; docs/rendering.md).
const uint MODEL_METALLIC_ROUGHNESS = 0u;
const uint MODEL_PBS = 1u;
const uint MODEL_LAMBERT_PHONG = 2u;
const uint MODEL_MIRROR = 3u;
const uint MODEL_REFRACTION = 4u;
const uint MODEL_REFRACTION_TWO_INTERFACES = 5u;

// Bit k: some material of the scene uses model k (render/scene_gpu.cpp shading_model_mask,
// set when ForwardPass builds its pipelines). The shaders hold only those models' code:
// lavapipe pays for the untaken branches of a uniform `if` too.
layout(constant_id = 2) const uint SCENE_SHADING_MODELS = 63u;
bool scene_uses(uint model) { return (SCENE_SHADING_MODELS & (1u << model)) != 0u; }

// One descriptor set per material: its factors and its five textures (a 1×1 white
// stand-in where the material has none; the index < 0 says to ignore it).
layout(set = 1, binding = 0, std430) readonly buffer Materials { Material materials[]; };
layout(set = 1, binding = 1) uniform sampler2D base_color_texture;
layout(set = 1, binding = 2) uniform sampler2D metallic_roughness_texture;
layout(set = 1, binding = 3) uniform sampler2D normal_texture;
layout(set = 1, binding = 4) uniform sampler2D occlusion_texture;
layout(set = 1, binding = 5) uniform sampler2D emissive_texture;
