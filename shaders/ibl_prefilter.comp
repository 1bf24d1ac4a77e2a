#version 460
#extension GL_GOOGLE_include_directive : require
// One level of a pre-convolved glossy cube. GGX (split sum, Karis 2013): n = v = r, GGX
// importance sampling, weights n·l. Phong (algorithms digest 2.3): the environment
// convolved with the normalised lobe (s + 1)/2π · cos^s around r, sampled in proportion to
// it, so every sample weighs the same. Each sample reads the source mip whose texel solid
// angle matches the sample's (Křivánek & Colbert 2008, "mip-filtered" sampling, +1 level
// bias), so a few bright texels do not turn into fireflies at low sample counts.
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform Params {
    uint size;          // of this level
    uint samples;
    float roughness;    // GGX, perceptual; alpha = roughness²
    float source_size;  // source level-0 face size
    float shininess;    // > 0: the Phong lobe of this exponent instead of GGX
} params;

float source_lod(float pdf, float max_lod) {
    float texel_omega = 4.0 * IBL_PI / (6.0 * params.source_size * params.source_size);
    float sample_omega = 1.0 / (float(params.samples) * pdf + 1e-6);
    return clamp(0.5 * log2(sample_omega / texel_omega) + 1.0, 0.0, max_lod);
}

vec3 phong(vec3 r, float max_lod) {
    float s = params.shininess;
    vec3 sum = vec3(0.0);
    for (uint i = 0u; i < params.samples; ++i) {
        vec3 l = importance_phong(hammersley(i, params.samples), s, r);
        float pdf = (s + 1.0) / (2.0 * IBL_PI) * pow(max(dot(r, l), 0.0), s);
        sum += textureLod(source, l, source_lod(pdf, max_lod)).rgb;
    }
    return sum / float(params.samples);
}

vec3 ggx(vec3 n, float max_lod) {
    float alpha = params.roughness * params.roughness;
    float alpha2 = alpha * alpha;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < params.samples; ++i) {
        vec3 h = importance_ggx(hammersley(i, params.samples), alpha, n);
        float n_dot_h = max(dot(n, h), 0.0);
        vec3 l = 2.0 * n_dot_h * h - n;
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        float pdf = ggx_distribution(n_dot_h, alpha2) * 0.25;  // D·(n·h)/(4 v·h) with v = n
        sum += textureLod(source, l, source_lod(pdf, max_lod)).rgb * n_dot_l;
        weight += n_dot_l;
    }
    return sum / max(weight, 1e-6);
}

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.size || id.y >= params.size) return;
    vec3 n = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(params.size));
    float max_lod = float(textureQueryLevels(source) - 1);
    vec3 result;
    if (params.shininess > 0.0) result = phong(n, max_lod);
    else if (params.roughness <= 0.0) result = textureLod(source, n, 0.0).rgb;
    else result = ggx(n, max_lod);
    imageStore(target, ivec3(id), vec4(result, 1.0));
}
