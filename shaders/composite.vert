#version 460
#extension GL_GOOGLE_include_directive : require
// The composite's quad (shaders/fullscreen.vert's two triangles), plus what is the same for
// every pixel of the pass, computed once per vertex and handed on as flat varyings: the
// tone mapping's q = α / (0.176 Y') from the adapted luminance (one 1×1 fetch per vertex, not
// per pixel) and 1 / Y_w² (tonemap.glsl), and the
// glare image's texel scale and clamp. lavapipe shades 8 pixels per SIMD step and runs a
// texture fetch per step, even of one texel; a flat varying is a register broadcast.
#include "tonemap.glsl"

layout(constant_id = 0) const bool kToneMap = false;
layout(constant_id = 1) const bool kGlare = false;

layout(push_constant) uniform Draw {
    uint eye_base;
    float key;    // α
    float white;  // Y_w
    uint pad;
    uvec2 render_extent;  // the rendered part of hdr_color
} draw;
layout(set = 0, binding = 2) uniform sampler2D exposure;    // x: Y'_now, y: adapted Y' (1×1)
layout(set = 0, binding = 3) uniform sampler2DArray glare;  // ¼ size: texel t covers pixels 4t … 4t+3

layout(location = 0) in vec2 in_corner;
layout(location = 0) out vec2 out_uv;
layout(location = 1) flat out vec2 out_tone;        // q, 1 / Y_w² (tonemap.glsl)
layout(location = 2) flat out vec2 out_glare_last;   // last rendered glare texel (centre coords) − 1/256
layout(location = 3) flat out vec2 out_glare_scale;  // 1 / the glare image's size in texels

void main() {
    out_uv = in_corner;
    gl_Position = vec4(in_corner * 2.0 - 1.0, 0.0, 1.0);
    out_tone = kToneMap ? vec2(tone_map_factor(texelFetch(exposure, ivec2(0), 0).y, draw.key), 1.0 / (draw.white * draw.white))
                        : vec2(1.0, 0.0);
    // See composite.frag, glare_at: 1/256 texel short of the last rendered texel's centre.
    out_glare_last = kGlare ? vec2((draw.render_extent + 3u) / 4u) - 1.0 - 1.0 / 256.0 : vec2(0.0);
    out_glare_scale = kGlare ? 1.0 / vec2(textureSize(glare, 0).xy) : vec2(0.0);
}
