#version 460
#extension GL_EXT_multiview : require
// Test source for the tone-mapping tests: the HDR image that enters tone mapping, in
// RGBA32F so that luminances a half float cannot hold (1e-9, 1e6) reach the chain.
// mode 0: every pixel `colour`; 1: a horizontal ramp colour · exp(mix(log_lo, log_hi, x))
// (right eye: reversed); 2: `colour`, with NaN, +Inf and −Inf in the first three columns;
// 3: colour · exp(log_hi) within 0.15 of the centre (in uv), colour · exp(log_lo) outside.
layout(push_constant) uniform Params {
    uint eye_base;
    uint mode;
    float log_lo, log_hi;
    vec4 colour;
} params;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    vec3 rgb = params.colour.rgb;
    if (params.mode == 1u) {
        float x = eye == 0u ? in_uv.x : 1.0 - in_uv.x;
        rgb *= exp(mix(params.log_lo, params.log_hi, x));
    } else if (params.mode == 2u) {
        float zero = params.log_lo;  // 0 at run time: NaN and ±Inf the compiler cannot fold
        int column = int(gl_FragCoord.x);
        if (column == 0) rgb = vec3(zero / zero);
        if (column == 1) rgb = vec3(1.0 / zero);
        if (column == 2) rgb = vec3(-1.0 / zero, 1.0, 1.0 / zero);
    } else if (params.mode == 3u) {
        rgb *= exp(length(in_uv - 0.5) < 0.15 ? params.log_hi : params.log_lo);
    }
    out_color = vec4(rgb, 1.0);
}
