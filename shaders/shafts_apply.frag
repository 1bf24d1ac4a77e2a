#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Light shafts, the merge (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp):
// L = e^{−σ_t s} · L_surface + σ_s · E · p(θ) · T_lit, before anything of the HDR chain
// reads the image (the meter, bloom, the camera effects, tone mapping). The pass draws onto
// the HDR image itself: it outputs (σ_s·E·p·T_lit, e^{−σ_t s}) and the blend
// (vk::GraphicsPipelineDesc::extinction_blend) makes destination × alpha + colour, the
// destination's alpha kept, so the surface's radiance is never fetched nor copied (on
// lavapipe a render-size RGBA16F fetch and store cost more than the blend's load). The
// forward pass already clamped the surface (sanitize_radiance), so no Inf meets a zero
// extinction. The extinction is exact per render pixel (s from its own depth), and so is the
// phase: Henyey–Greenstein with g for this pixel's own direction against the sunlight.
// T_lit = the estimate in the march's packed lit-transmittance image (shafts.frag; after the
// block sum, the full estimate, packed_sum_y.frag), at 1/D size upsampled depth-aware by one
// gather (shafts.glsl upsampled_packed_estimate_at), so no light leaks across a silhouette
// from the surface behind or in front.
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
layout(set = 0, binding = 1) uniform sampler2DArray depth;  // this pass's pixels' (the inset's with kInset)
layout(set = 0, binding = 2) uniform usampler2DArray lit_transmittance;  // packed (estimate, representative view depth)
layout(location = 0) in vec3 in_to_near;  // shafts_apply.vert: eye → near-plane point
layout(location = 1) flat in float in_near_depth;
layout(location = 2) flat in vec3 in_light_travel;
layout(location = 3) flat in vec3 in_scattering;  // σ_s · E
layout(location = 4) flat in vec2 in_lit_texel_scale;  // 1 / the lit-transmittance image's size
layout(location = 0) out vec4 out_color;

float henyey_greenstein(float cos_theta, float g) {
    float d = max(1.0 + g * g - 2.0 * g * cos_theta, 1e-6);
    return (1.0 - g * g) / (4.0 * PI * d * sqrt(d));
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float z = texelFetch(depth, ivec3(pixel, eye), 0).r;
    // The view ray (shafts.glsl view_ray_at, from the interpolated near-plane vector): unit
    // direction, and the distance to the surface, capped at the medium's far distance.
    float near_distance = length(in_to_near);
    vec3 direction = in_to_near / near_distance;
    float distance = z > near_distance / params.far_m ? near_distance / z : params.far_m;  // also NaN depth → far
    float pixel_depth = z > in_near_depth / params.far_m ? in_near_depth / z : params.far_m;
    vec2 at = vec2(pixel) + 0.5;
    if (kInset) {
        vec4 map = params.field_from_inset[eye];
        at = ((vec2(pixel) + 0.5) / vec2(params.inset_extent) * map.xy + map.zw) * vec2(params.render_extent);
    }
    float phase = henyey_greenstein(dot(in_light_travel, -direction), params.g);
    float lit = !kInset && kDivisor == 1
        ? unpack_estimate(texelFetch(lit_transmittance, ivec3(pixel, eye), 0).r).x
        : upsampled_packed_estimate_at(lit_transmittance, in_lit_texel_scale, at, pixel_depth, eye, kDivisor,
                                       ivec2(params.extent), params.same_fraction);
    out_color = vec4(sanitize_radiance(in_scattering * phase * lit), exp(-params.sigma_t * distance));
}
