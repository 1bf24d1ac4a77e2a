#version 460
#extension GL_EXT_multiview : require
// The roofline's fullscreen probe (render/roofline.cpp): FETCHES bilinear fetches per pixel
// from a same-sized source, each at a pixel corner so that every one blends four texels;
// FETCHES = 0 is the trivial pass (no fetch, one store). What a fullscreen pass with that
// many fetches costs on this device, the floor a real pass is compared with.
layout(constant_id = 0) const int FETCHES = 1;

layout(set = 0, binding = 0) uniform sampler2DArray source;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

void main() {
    if (FETCHES == 0) {
        out_color = vec4(in_uv, float(gl_ViewIndex), 1.0);
        return;
    }
    vec2 texel = 1.0 / vec2(textureSize(source, 0).xy);
    vec4 sum = vec4(0.0);
    for (int i = 0; i < FETCHES; ++i) {
        vec2 corner = vec2(float(i % 4) - 1.5, float(i / 4) - 1.5);
        sum += texture(source, vec3(in_uv + corner * texel, float(gl_ViewIndex)));
    }
    out_color = sum / float(FETCHES);
}
