#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Light shafts, the merge (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp):
// L = e^{−σ_t s} · L_surface + σ_s · E · p(θ) · T_lit, before anything of the HDR chain
// reads the image (the meter, bloom, the camera effects, tone mapping). The extinction is
// exact per render pixel (s from its own depth), and so is the phase: Henyey–Greenstein
// with g for this pixel's own direction against the sunlight. T_lit = x / y of the march's
// lit-transmittance image (shafts.frag; after the block sum, the full estimate), at 1/D
// size upsampled depth-aware: the bilinear weights of the four nearest texels, each only
// if its representative pixel sees this pixel's surface (shafts.glsl), else the texel of
// the nearest depth alone, so no light leaks across a silhouette from the surface behind
// or in front.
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

float estimate(ivec2 texel, uint eye) {
    vec2 v = texelFetch(lit_transmittance, ivec3(texel, eye), 0).xy;
    return v.y > 0.0 ? v.x / v.y : 0.0;
}

float henyey_greenstein(float cos_theta, float g) {
    float d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-6);
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

float upsampled(ivec2 pixel, float pixel_depth, uint eye) {
    if (kDivisor == 1) return estimate(pixel, eye);
    ivec2 last_texel = ivec2(params.extent) - 1;
    ivec2 last_pixel = ivec2(params.render_extent) - 1;
    vec2 f = (vec2(pixel) - float(kDivisor / 2)) / float(kDivisor);
    ivec2 base = ivec2(floor(f));
    vec2 w = f - vec2(base);
    float sum = 0.0;
    float total = 0.0;
    float nearest = 0.0;
    float nearest_gap = 1e30;
    for (int i = 0; i < 4; ++i) {
        ivec2 corner = ivec2(i & 1, i >> 1);
        ivec2 texel = clamp(base + corner, ivec2(0), last_texel);
        float weight = (corner.x == 1 ? w.x : 1.0 - w.x) * (corner.y == 1 ? w.y : 1.0 - w.y);
        float d = linear_depth(eye, texelFetch(depth, ivec3(fraction_pixel(texel, kDivisor, last_pixel), eye), 0).r,
                               params.far_m);
        float value = estimate(texel, eye);
        float gap = abs(d - pixel_depth);
        if (gap < nearest_gap) {
            nearest_gap = gap;
            nearest = value;
        }
        if (same_surface(d, pixel_depth, params.same_fraction)) {
            sum += weight * value;
            total += weight;
        }
    }
    return total > 1e-6 ? sum / total : nearest;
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
    vec3 in_scattered = params.sigma_s * phase * irradiance * upsampled(pixel, linear_depth(eye, z, params.far_m), eye);
    out_color = vec4(sanitize_radiance(surface * exp(-params.sigma_t * ray.distance) + in_scattered), source.a);
}
