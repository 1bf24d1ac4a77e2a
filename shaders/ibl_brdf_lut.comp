#version 460
#extension GL_GOOGLE_include_directive : require
// The split-sum environment BRDF (Karis 2013): for n·v (x) and perceptual roughness (y),
// the scale A and bias B to F0 of the GGX BRDF integrated over the hemisphere with the
// height-correlated Smith visibility of forward.frag, so IBL and analytic lights share
// one BRDF. Stored as RGBA16F (R = A, G = B): the 4-channel half format is storage-capable
// on every Vulkan device, two-channel ones need an optional feature.
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform writeonly image2D target;
layout(push_constant) uniform Params { uint size; uint samples; } params;

// Mirrors visibility_smith() in forward.frag.
float visibility(float n_dot_v, float n_dot_l, float a2) {
    float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-6);
}

void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    if (id.x >= params.size || id.y >= params.size) return;
    float n_dot_v = (float(id.x) + 0.5) / float(params.size);
    float roughness = (float(id.y) + 0.5) / float(params.size);
    float alpha = roughness * roughness;
    float a2 = alpha * alpha;
    vec3 n = vec3(0.0, 0.0, 1.0);
    vec3 v = vec3(sqrt(1.0 - n_dot_v * n_dot_v), 0.0, n_dot_v);
    vec2 ab = vec2(0.0);
    for (uint i = 0u; i < params.samples; ++i) {
        vec3 h = importance_ggx(hammersley(i, params.samples), alpha, n);
        float v_dot_h = max(dot(v, h), 0.0);
        vec3 l = 2.0 * v_dot_h * h - v;
        float n_dot_l = l.z;
        if (n_dot_l <= 0.0) continue;
        // BRDF·(n·l)/pdf with pdf = D·(n·h)/(4 v·h): F · V · 4 (n·l)(v·h)/(n·h).
        float g = visibility(n_dot_v, n_dot_l, a2) * 4.0 * n_dot_l * v_dot_h / max(h.z, 1e-6);
        float fc = pow(1.0 - v_dot_h, 5.0);
        ab += vec2(1.0 - fc, fc) * g;
    }
    imageStore(target, ivec2(id), vec4(ab / float(params.samples), 0.0, 1.0));
}
