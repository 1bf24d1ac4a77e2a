#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// A foveated frame's inset reads the periphery's ambient obscurance (render/passes/ao_pass.hpp
// AoInsetPass; docs/rendering.md, "Foveated rendering", "Effects on the inset"): the
// (A·w, w) pairs of the render-size accessibility, bilinear at this inset pixel's place in
// the field, into the inset-sized image the inset's forward pass reads at its own pixel.
// Four texelFetches clamped to the periphery's rendered part (a bilinear fetch's weight-0
// neighbour beyond it is undefined below scale 1). With colour bleeding the (Σ L·w,
// disoccluded·w) of ao_bleeding too, with the same weights, so the forward pass's ratio to
// w is the same weighted mean as the accessibility's.
layout(constant_id = 0) const bool kBleeding = false;

layout(push_constant) uniform Params {
    uint eye_base;
    uint pad;
    uvec2 render_extent;  // the periphery's rendered part
    uvec2 inset_extent;
    uvec2 pad2;
    vec4 field_from_inset[2];  // uv_field = uv_inset · xy + zw, per eye
} params;
layout(set = 0, binding = 1) uniform sampler2DArray accessibility;
layout(set = 0, binding = 2) uniform sampler2DArray bleeding;  // kBleeding: ao_bleeding
layout(location = 0) out vec2 out_accessibility;
layout(location = 1) out vec4 out_bleeding;

vec4 bilinear(sampler2DArray image, ivec2 t0, ivec2 t1, vec2 f, uint eye) {
    vec4 top = mix(texelFetch(image, ivec3(t0, eye), 0), texelFetch(image, ivec3(t1.x, t0.y, eye), 0), f.x);
    vec4 bottom = mix(texelFetch(image, ivec3(t0.x, t1.y, eye), 0), texelFetch(image, ivec3(t1, eye), 0), f.x);
    return mix(top, bottom, f.y);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    vec4 map = params.field_from_inset[eye];
    vec2 uv = gl_FragCoord.xy / vec2(params.inset_extent) * map.xy + map.zw;
    ivec2 last = ivec2(params.render_extent) - 1;
    vec2 t = clamp(uv * vec2(params.render_extent) - 0.5, vec2(0.0), vec2(last));
    ivec2 t0 = ivec2(floor(t));
    ivec2 t1 = min(t0 + 1, last);
    vec2 f = t - vec2(t0);
    out_accessibility = bilinear(accessibility, t0, t1, f, eye).xy;
    if (kBleeding) out_bleeding = bilinear(bleeding, t0, t1, f, eye);
}
