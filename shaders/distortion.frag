#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// Produces the panel image from the eye's rendered image. With distortion on, each panel
// pixel's tangent-space position t (relative to the optical axis) samples the render at
// t·(1 + k1 r² + k2 r⁴)·chroma[c] per colour channel, pre-compensating the lens' pincushion
// and its chromatic aberration. Timewarp then rotates that direction from the pose the
// panel will show into the pose the image was rendered for (rotation only). The input is
// already display-encoded (display_encode.frag); the sRGB images decode on fetch and
// encode on write, so filtering happens on linear values.
#include "frame.glsl"

layout(push_constant) uniform Draw { uint eye_base; } draw;
layout(set = 0, binding = 1) uniform sampler2DArray display_color;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

// Tangent position in the display pose -> tangent position in the rendered image.
vec2 timewarp(vec2 t, uint eye, out bool behind) {
    vec3 d = mat3(frame.timewarp[eye]) * vec3(t, -1.0);
    behind = d.z > -1e-6;
    return d.xy / -d.z;
}

float channel(vec2 t, float scale, int c, vec4 tf, uint eye) {
    bool behind;
    vec2 s = timewarp(t * scale, eye, behind);
    if (behind) return 0.0;
    vec2 uv = vec2((s.x - tf.x) / (tf.y - tf.x), (tf.z - s.y) / (tf.z - tf.w));
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0)))) return 0.0;
    return textureLod(display_color, vec3(uv * frame.render_scale.xy, float(eye)), 0.0)[c];
}

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec4 tf = frame.eyes[eye].tan_fov;
    vec2 t = vec2(mix(tf.x, tf.y, in_uv.x), mix(tf.z, tf.w, in_uv.y));
    vec3 color;
    if (frame.distortion.z > 0.5) {
        float r2 = dot(t, t);
        float radial = 1.0 + frame.distortion.x * r2 + frame.distortion.y * r2 * r2;
        for (int c = 0; c < 3; ++c) color[c] = channel(t, radial * frame.chroma[c], c, tf, eye);
    } else {
        for (int c = 0; c < 3; ++c) color[c] = channel(t, 1.0, c, tf, eye);
    }
    out_color = vec4(color, 1.0);
}
