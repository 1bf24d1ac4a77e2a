#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Light shafts, the merge (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp):
// L = e^{−σ_t s} · L_surface + σ_s · E · p(θ) · T_lit, before anything of the HDR chain
// reads the image (the meter, bloom, the camera effects, tone mapping). The extinction is
// exact per render pixel (s from its own depth), and so is the phase: Henyey–Greenstein
// with g for this pixel's own direction against the sunlight. T_lit = x / y of the march's
// lit-transmittance image (shafts.frag; after the block sum, the full estimate), at 1/D
// size upsampled depth-aware (shafts.glsl upsampled_estimate), so no light leaks across a
// silhouette from the surface behind or in front.
#include "frame.glsl"
#include "tonemap.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const int kDivisor = 1;

layout(push_constant) uniform Params {
    uint eye_base;
    float sigma_t;
    float sigma_s;  // 0 without a directional light: nothing scatters in
    float g;
    float far_m;
    float same_fraction;
    uint light;  // the sun's index in frame.lights
    uint pad;
    uvec2 render_extent;
    uvec2 extent;  // the rendered part of the lit-transmittance image
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(set = 0, binding = 3) uniform sampler2DArray lit_transmittance;  // (Σ, weight)
layout(location = 0) out vec4 out_color;

float henyey_greenstein(float cos_theta, float g) {
    float d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-6);
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(depth, ivec3(pixel, eye), 0).r;
    ViewRay ray = view_ray(eye, pixel, vec2(params.render_extent), z, params.far_m);
    vec4 source = texelFetch(hdr_color, ivec3(pixel, eye), 0);
    vec3 surface = sanitize_radiance(source.rgb);
    Light sun = frame.lights[params.light];
    vec3 irradiance = sun.color_intensity.rgb * sun.color_intensity.w;
    float phase = henyey_greenstein(dot(normalize(sun.direction_range.xyz), -ray.direction), params.g);
    float lit = upsampled_estimate(lit_transmittance, depth, pixel, linear_depth(eye, z, params.far_m), eye, kDivisor,
                                   ivec2(params.extent), ivec2(params.render_extent), params.far_m, params.same_fraction);
    vec3 in_scattered = params.sigma_s * phase * irradiance * lit;
    out_color = vec4(sanitize_radiance(surface * exp(-params.sigma_t * ray.distance) + in_scattered), source.a);
}
