#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The luminance meter's first step at ¼ of the render size per axis: each texel holds
// Σ w·log(δ + Y) and Σ w over its 4×4 block of HDR pixels (both eyes, one layer each),
// w the centre weight. Exact per pixel (log before averaging), so the geometric mean of
// the exposure pass equals the digest's formula over every rendered pixel.
#include "frame.glsl"
#include "tonemap.glsl"

layout(push_constant) uniform Params {
    uint eye_base;
    float center_weight;  // 0: every pixel counts the same; 1: only the gaze area
    uvec2 render_extent;  // the rendered part of hdr_color
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(location = 0) out vec2 out_log_weight;

// The gaze area: a Gaussian of 10° around the eye's optical axis (sizes in degrees of
// visual angle, so the weighting does not change with the render scale or the headset).
const float kGazeSigmaRad = radians(10.0);

float centre_weight(vec2 uv, uint eye) {
    if (params.center_weight <= 0.0) return 1.0;
    vec4 t = frame.eyes[eye].tan_fov;  // left, right, up, down
    vec2 tangent = vec2(mix(t.x, t.y, uv.x), mix(t.z, t.w, uv.y));
    float angle = atan(length(tangent));
    return mix(1.0, exp(-angle * angle / (2.0 * kGazeSigmaRad * kGazeSigmaRad)), params.center_weight);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 base = ivec2(gl_FragCoord.xy) * 4;
    ivec2 extent = ivec2(params.render_extent);
    float sum = 0.0, weight = 0.0;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            ivec2 p = base + ivec2(x, y);
            if (p.x >= extent.x || p.y >= extent.y) continue;
            vec3 rgb = sanitize_radiance(texelFetch(hdr_color, ivec3(p, eye), 0).rgb);
            float w = centre_weight((vec2(p) + 0.5) / vec2(extent), eye);
            sum += w * log(kLogDelta + xyz_luminance(rgb));
            weight += w;
        }
    }
    out_log_weight = vec2(sum, weight);
}
