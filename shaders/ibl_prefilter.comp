#version 460
#extension GL_GOOGLE_include_directive : require
// One level of the GGX pre-filtered specular cube (split sum, Karis 2013): n = v = r, GGX
// importance sampling, weights n·l. Each sample reads the source mip whose texel solid
// angle matches the sample's (Křivánek & Colbert 2008, "mip-filtered" sampling, +1 level
// bias), so a few bright texels do not turn into fireflies at low sample counts.
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0) uniform samplerCube source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform Params {
    uint size;          // of this level
    uint samples;
    float roughness;    // perceptual; alpha = roughness²
    float source_size;  // source level-0 face size
} params;

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.size || id.y >= params.size) return;
    vec3 n = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(params.size));
    if (params.roughness <= 0.0) {
        imageStore(target, ivec3(id), vec4(textureLod(source, n, 0.0).rgb, 1.0));
        return;
    }
    float alpha = params.roughness * params.roughness;
    float alpha2 = alpha * alpha;
    float texel_omega = 4.0 * IBL_PI / (6.0 * params.source_size * params.source_size);
    float max_lod = float(textureQueryLevels(source) - 1);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < params.samples; ++i) {
        vec3 h = importance_ggx(hammersley(i, params.samples), alpha, n);
        float n_dot_h = max(dot(n, h), 0.0);
        vec3 l = 2.0 * n_dot_h * h - n;
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        float pdf = ggx_distribution(n_dot_h, alpha2) * 0.25;  // D·(n·h)/(4 v·h) with v = n
        float sample_omega = 1.0 / (float(params.samples) * pdf + 1e-6);
        float lod = clamp(0.5 * log2(sample_omega / texel_omega) + 1.0, 0.0, max_lod);
        sum += textureLod(source, l, lod).rgb * n_dot_l;
        weight += n_dot_l;
    }
    imageStore(target, ivec3(id), vec4(sum / max(weight, 1e-6), 1.0));
}
