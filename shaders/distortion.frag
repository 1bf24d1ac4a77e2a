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

layout(set = 0, binding = 1) uniform sampler2DArray display_color;
layout(location = 0) in vec2 in_uv;
layout(location = 1) flat in vec4 in_tan_fov;  // tan of left, right, up, down
layout(location = 2) flat in vec3 in_warp0;    // timewarp rotation, columns
layout(location = 3) flat in vec3 in_warp1;
layout(location = 4) flat in vec3 in_warp2;
layout(location = 5) flat in float in_layer;
layout(location = 0) out vec4 out_color;

// Tangent position in the display pose -> the render's uv, and whether it is on the image
// (in front of the eye and inside its fov). Branch-free: lavapipe runs both sides anyway.
vec3 source_uv(vec2 t) {
    vec3 d = mat3(in_warp0, in_warp1, in_warp2) * vec3(t, -1.0);
    vec2 s = d.xy / max(-d.z, 1e-6);
    vec4 tf = in_tan_fov;
    vec2 uv = vec2((s.x - tf.x) / (tf.y - tf.x), (tf.z - s.y) / (tf.z - tf.w));
    float inside = float(d.z < 0.0 && all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))));
    return vec3(uv * frame.render_scale.xy, inside);
}

float channel(vec2 t, int c) {
    vec3 uv = source_uv(t);
    return textureLod(display_color, vec3(uv.xy, in_layer), 0.0)[c] * uv.z;
}

void main() {
    vec4 tf = in_tan_fov;
    vec2 t = vec2(mix(tf.x, tf.y, in_uv.x), mix(tf.z, tf.w, in_uv.y));
    vec3 color;
    if (frame.distortion.z > 0.5) {
        float r2 = dot(t, t);
        float radial = 1.0 + frame.distortion.x * r2 + frame.distortion.y * r2 * r2;
        if (frame.chroma.r == frame.chroma.g && frame.chroma.g == frame.chroma.b) {
            // No chromatic aberration to undo: one fetch instead of three.
            vec3 uv = source_uv(t * (radial * frame.chroma.g));
            color = textureLod(display_color, vec3(uv.xy, in_layer), 0.0).rgb * uv.z;
        } else {
            for (int c = 0; c < 3; ++c) color[c] = channel(t * (radial * frame.chroma[c]), c);
        }
    } else {
        vec3 uv = source_uv(t);
        color = textureLod(display_color, vec3(uv.xy, in_layer), 0.0).rgb * uv.z;
    }
    out_color = vec4(color, 1.0);
}
