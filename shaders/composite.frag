#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The chain's one full-resolution pass: tone mapping (when the scene asks; section 4.1 of
// the digest, the adapted luminance from the exposure pass, the same for both eyes) and
// the display encoding, into an 8-bit sRGB image at render resolution, which the
// distortion pass then resamples (an 8-bit bilinear fetch is ~3× cheaper than a
// half-float one on lavapipe, and distortion needs three per pixel). Without tone mapping
// the transform is a clamp to [0, 1].
#include "frame.glsl"
#include "tonemap.glsl"

layout(constant_id = 0) const bool kToneMap = false;

layout(push_constant) uniform Draw {
    uint eye_base;
    float key;    // α
    float white;  // Y_w
} draw;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2D exposure;  // x: Y'_now, y: adapted Y' (1×1)
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

vec3 srgb_encode(vec3 linear) {
    return mix(linear * 12.92, 1.055 * pow(linear, vec3(1.0 / 2.4)) - 0.055, greaterThan(linear, vec3(0.0031308)));
}

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec3 color = textureLod(hdr_color, vec3(in_uv * frame.render_scale.xy, float(eye)), 0.0).rgb;
    color = mix(color, vec3(0.0), isnan(color));
    if (kToneMap) color = tone_map(sanitize_radiance(color), texelFetch(exposure, ivec2(0), 0).y, draw.key, draw.white);
    out_color = vec4(srgb_encode(clamp(color, 0.0, 1.0)), 1.0);
}
