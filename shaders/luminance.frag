#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The luminance meter's first step at ¼ of the render size per axis: each texel holds
// Σ w·log(δ + Y) and Σ w over its 4×4 block of HDR pixels (both eyes, one layer each),
// w the centre weight. Exact per pixel (log before averaging), so the geometric mean of
// the exposure pass equals the digest's formula over every rendered pixel.
#include "frame.glsl"
#include "tonemap.glsl"

// Centre weighting asked for (center_weight > 0): a specialisation, because lavapipe runs
// both sides of a branch, so a uniform `if` would still pay the weight's atan and exp per pixel.
layout(constant_id = 0) const bool kCentreWeighted = false;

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
    vec4 t = frame.eyes[eye].tan_fov;  // left, right, up, down
    vec2 tangent = vec2(mix(t.x, t.y, uv.x), mix(t.z, t.w, uv.y));
    float angle = atan(length(tangent));
    return mix(1.0, exp(-angle * angle / (2.0 * kGazeSigmaRad * kGazeSigmaRad)), params.center_weight);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 base = ivec2(gl_FragCoord.xy) * 4;
    ivec2 extent = ivec2(params.render_extent);
    // Unweighted: Σ log(δ + Y) = log Π (δ + Y), the product kept as mantissa × 2^exponent
    // (frexp: exact, no overflow or underflow for 16 factors of 1e-12 … 4e5), so one log per
    // block instead of 16. Pixels beyond the rendered part count as the factor 1 with weight 0.
    float mantissa = 1.0, sum = 0.0, weight = 0.0;
    int exponent = 0;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            ivec2 p = base + ivec2(x, y);
            bool inside = p.x < extent.x && p.y < extent.y;
            vec3 rgb = sanitize_radiance(texelFetch(hdr_color, ivec3(min(p, extent - 1), eye), 0).rgb);
            float value = kLogDelta + xyz_luminance(rgb);
            if (kCentreWeighted) {
                float w = inside ? centre_weight((vec2(p) + 0.5) / vec2(extent), eye) : 0.0;
                sum += w * log(value);
                weight += w;
            } else {
                int e;
                mantissa *= frexp(inside ? value : 1.0, e);
                exponent += e;
                weight += inside ? 1.0 : 0.0;
            }
        }
    }
    if (!kCentreWeighted) sum = log(mantissa) + float(exponent) * log(2.0);
    out_log_weight = vec2(sum, weight);
}
