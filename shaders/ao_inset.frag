#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A foveated frame's inset reads the periphery's ambient obscurance (render/passes/ao_pass.hpp
// AoInsetPass; docs/rendering.md, "Foveated rendering", "Effects on the inset"): the
// (A·w, w) pairs of the render-size accessibility, bilinear at this inset pixel's place in
// the field, into the inset-sized image the inset's forward pass reads at its own pixel.
// Four texelFetches clamped to the periphery's rendered part (a bilinear fetch's weight-0
// neighbour beyond it is undefined below scale 1).

layout(push_constant) uniform Params {
    uint eye_base;
    uint pad;
    uvec2 render_extent;  // the periphery's rendered part
    uvec2 inset_extent;
    uvec2 pad2;
    vec4 field_from_inset[2];  // uv_field = uv_inset · xy + zw, per eye
} params;
layout(set = 0, binding = 1) uniform sampler2DArray accessibility;
layout(location = 0) out vec2 out_accessibility;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    vec4 map = params.field_from_inset[eye];
    vec2 uv = gl_FragCoord.xy / vec2(params.inset_extent) * map.xy + map.zw;
    ivec2 last = ivec2(params.render_extent) - 1;
    vec2 t = clamp(uv * vec2(params.render_extent) - 0.5, vec2(0.0), vec2(last));
    ivec2 t0 = ivec2(floor(t));
    ivec2 t1 = min(t0 + 1, last);
    vec2 f = t - vec2(t0);
    vec2 top = mix(texelFetch(accessibility, ivec3(t0, eye), 0).xy, texelFetch(accessibility, ivec3(t1.x, t0.y, eye), 0).xy, f.x);
    vec2 bottom = mix(texelFetch(accessibility, ivec3(t0.x, t1.y, eye), 0).xy, texelFetch(accessibility, ivec3(t1, eye), 0).xy, f.x);
    out_accessibility = mix(top, bottom, f.y);
}
