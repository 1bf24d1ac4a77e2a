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
// A foveated frame's inset (docs/rendering.md, "Foveated rendering", "Effects on the inset"):
// this pass's pixels are the inset's (its colour and depth), the lit transmittance the
// periphery's, read where the pixel lies in the field, depth-aware by the inset's depth.
layout(constant_id = 1) const bool kInset = false;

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
    uvec2 inset_extent;  // kInset: the inset's size
    uvec2 pad2;
    vec4 field_from_inset[2];  // kInset: uv_field = uv_inset · xy + zw, per eye
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;  // this pass's pixels' (the inset's with kInset)
layout(set = 0, binding = 3) uniform sampler2DArray lit_transmittance;  // (Σ, weight)
layout(set = 0, binding = 4) uniform sampler2DArray field_depth;  // the render-size depth the estimate is for
layout(location = 0) out vec4 out_color;

float henyey_greenstein(float cos_theta, float g) {
    float d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-6);
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(depth, ivec3(pixel, eye), 0).r;
    // This pixel's centre in the field's render pixels: itself, or the inset's place there
    // (the inset's projection and the field's share the near plane, so z is one depth).
    vec2 at = vec2(pixel) + 0.5;
    if (kInset) {
        vec4 map = params.field_from_inset[eye];
        at = ((vec2(pixel) + 0.5) / vec2(params.inset_extent) * map.xy + map.zw) * vec2(params.render_extent);
    }
    ViewRay ray = view_ray_at(eye, at, vec2(params.render_extent), z, params.far_m);
    vec4 source = texelFetch(hdr_color, ivec3(pixel, eye), 0);
    vec3 surface = sanitize_radiance(source.rgb);
    Light sun = frame.lights[params.light];
    vec3 irradiance = sun.color_intensity.rgb * sun.color_intensity.w;
    float phase = henyey_greenstein(dot(normalize(sun.direction_range.xyz), -ray.direction), params.g);
    float lit = kInset
        ? upsampled_estimate_at(lit_transmittance, field_depth, at, linear_depth(eye, z, params.far_m), eye, kDivisor,
                                ivec2(params.extent), ivec2(params.render_extent), params.far_m, params.same_fraction)
        : upsampled_estimate(lit_transmittance, depth, pixel, linear_depth(eye, z, params.far_m), eye, kDivisor,
                             ivec2(params.extent), ivec2(params.render_extent), params.far_m, params.same_fraction);
    vec3 in_scattered = params.sigma_s * phase * irradiance * lit;
    out_color = vec4(sanitize_radiance(surface * exp(-params.sigma_t * ray.distance) + in_scattered), source.a);
}
