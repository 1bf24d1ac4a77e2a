// The material table and textures of one draw (render/scene_gpu.cpp writes them).
struct Material {
    vec4 base_color;
    vec4 emissive_alpha_cutoff;   // rgb emissive, a alpha cutoff
    vec4 params;                  // x metallic, y roughness, z normal scale, w occlusion strength
    ivec4 textures0;              // base colour, metallic-roughness, normal, occlusion
    ivec4 textures1;              // x emissive, y alpha mode (0 opaque, 1 mask, 2 blend), z specular AA (1 on)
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

// Some material of the scene is alpha-masked (render/passes/forward_pass.cpp). Without one
// the fragment shader holds no `discard`, so the device may test depth before shading.
layout(constant_id = 3) const bool SCENE_HAS_ALPHA_MASK = true;
// MSAA with alpha to coverage (docs/rendering.md, "Anti-aliasing"): masked materials
// output a sharpened alpha that the pipeline turns into sample coverage, instead of a
// discard below the cutoff. Only set with more than one sample per pixel.
layout(constant_id = 6) const bool ALPHA_TO_COVERAGE = false;
// The scene's antialiasing.specular: materials with specular AA on widen their roughness.
layout(constant_id = 7) const bool SPECULAR_AA = true;

// Bit k: this pipeline's material has texture slot k (0 base colour, 1 metallic-roughness,
// 2 normal, 3 occlusion, 4 emissive; render/passes/forward_pass.cpp builds one pipeline per
// material variant). A slot without a texture is a constant −1 index, so its fetch, and the
// normal map's tangent frame, are compiled out: lavapipe pays for an untaken branch's work.
layout(constant_id = 11) const uint MATERIAL_TEXTURES = 31u;
bool material_has_texture(uint slot) { return (MATERIAL_TEXTURES & (1u << slot)) != 0u; }
// The pipeline's material variant's shading model (MODEL_*) and alpha mode (0 opaque, 1
// mask, 2 blend), or kFromTable: the material table's (the sky, the ablations). Known, the
// model's and the mode's comparisons fold, so only that model's code is left.
const uint kFromTable = 0xFFFFFFFFu;
layout(constant_id = 12) const uint MATERIAL_MODEL = kFromTable;
layout(constant_id = 13) const uint MATERIAL_ALPHA_MODE = kFromTable;

// Measurement only (`parallax bench --forward-ablation`, docs/performance.md): each bit
// drops one part of the forward shaders' work to see what it costs. 0 in every real frame.
layout(constant_id = 5) const uint FORWARD_ABLATION = 0u;
const uint ABLATE_IBL = 1u;        // no environment lighting (no IBL fetches)
const uint ABLATE_LIGHTS = 2u;     // no punctual lights
const uint ABLATE_MATERIAL = 4u;   // the material from a constant, not the table (no per-fragment read)
const uint ABLATE_SHADING = 8u;    // base colour only: raster, interpolation and store
// The state before an optimisation, to measure it: the light loop bounded by the uniform
// count, and the alpha-mask `discard` kept although no material masks.
const uint UNDO_CONSTANT_LIGHT_LOOP = 16u;
const uint UNDO_NO_DISCARD = 32u;
bool ablated(uint part) { return (FORWARD_ABLATION & part) != 0u; }

// One descriptor set per material: its factors and its five textures (a 1×1 white
// stand-in where the material has none; the index < 0 says to ignore it). The factors are
// a uniform block of their own (render/scene_gpu.cpp binds each set at its material's
// offset), not an entry of a storage buffer indexed by the draw: lavapipe reads a uniform
// block once for all lanes, but an indexed storage-buffer read per lane, with its bounds
// check, and that read was about a fifth of the forward pass (docs/performance.md).
layout(set = 1, binding = 0, std140) uniform MaterialBlock { Material draw_material; };
layout(set = 1, binding = 1) uniform sampler2D base_color_texture;
layout(set = 1, binding = 2) uniform sampler2D metallic_roughness_texture;
layout(set = 1, binding = 3) uniform sampler2D normal_texture;
layout(set = 1, binding = 4) uniform sampler2D occlusion_texture;
layout(set = 1, binding = 5) uniform sampler2D emissive_texture;
