#version 460
// Per fragment: the interpolated, already timewarped direction of each channel, divided
// onto the render's image plane, then one fetch per channel (one in all when the lens has
// no chromatic aberration). Black where a channel's direction leaves the rendered image,
// exactly as distortion.frag does. A foveated frame (docs/rendering.md, "Foveated
// rendering") also fetches the full-resolution inset where the direction falls inside it,
// weighted up linearly from 0 at the inset's border to 1 at `blend` of its extent inside.
// The pass draws each triangle with the variant its region needs (render/foveation.hpp,
// LensRegion): lavapipe runs both sides of a branch for every pixel of a block, so a blend
// shader run everywhere pays both images' fetches everywhere.
layout(constant_id = 0) const bool kOneFetch = false;
layout(constant_id = 1) const int kRegion = 0;  // LensRegion: 0 periphery only, 1 blend band, 2 inset only

layout(set = 0, binding = 1) uniform sampler2DArray display_color;
layout(set = 0, binding = 2) uniform sampler2DArray display_color_inset;  // foveated only
layout(location = 0) noperspective in vec3 in_dir_r;  // per channel: (eye-image texel uv · w, w)
layout(location = 1) noperspective in vec3 in_dir_g;
layout(location = 2) noperspective in vec3 in_dir_b;
layout(location = 3) flat in vec3 in_scale_layer;
layout(location = 4) flat in vec4 in_inset_map;  // inset uv = scaled uv · xy + zw
layout(location = 5) flat in float in_blend;
layout(location = 0) out vec4 out_color;

// The eye image's texel position: kept half a texel inside the rendered part (the
// governor's and the periphery's scale), so the bilinear footprint at the field's edge
// never reaches texels this frame did not render (at scale 1 the sampler's clamp to edge
// does the same; below it they hold stale or uninitialised data).
vec3 field_texel(vec2 uv, vec2 half_texel) {
    return vec3(clamp(uv, half_texel, in_scale_layer.xy - half_texel), in_scale_layer.z);
}

vec4 fetch(vec3 p, vec2 half_texel) {
    vec2 uv = p.xy / max(p.z, 1e-6);  // in the eye image, scaled: the field is [0, scale]
    float inside = float(p.z > 0.0 && uv == clamp(uv, vec2(0.0), in_scale_layer.xy));
    // texture(), not textureLod(): lavapipe's implicit-LOD path is measurably faster here
    // (0.93x the pass, docs/performance.md "Lens mesh"), and the eye image has one level,
    // so both read the same texels. The blend below stays explicit: it runs in
    // non-uniform control flow, where implicit derivatives are undefined.
    if (kRegion == 0) return texture(display_color, field_texel(uv, half_texel)) * inside;
    vec2 uv_inset = uv * in_inset_map.xy + in_inset_map.zw;
    if (kRegion == 2) return textureLod(display_color_inset, vec3(uv_inset, in_scale_layer.z), 0.0) * inside;
    vec2 edge = min(uv_inset, 1.0 - uv_inset);  // to the inset's nearer border, in its extents
    float w = clamp(min(edge.x, edge.y) / max(in_blend, 1e-6), 0.0, 1.0) * inside;
    // The periphery only where it shows (not in the centre: one fetch per channel there);
    // mix() at w = 1 is the inset's value exactly: the centre equals the full-resolution frame.
    vec4 color = vec4(0.0);
    if (w < 1.0) color = textureLod(display_color, field_texel(uv, half_texel), 0.0) * inside;
    if (w > 0.0) color = mix(color, textureLod(display_color_inset, vec3(uv_inset, in_scale_layer.z), 0.0), w);
    return color;
}

void main() {
    vec2 half_texel = 0.5 / vec2(textureSize(display_color, 0).xy);
    vec3 color;
    if (kOneFetch) {
        color = fetch(in_dir_g, half_texel).rgb;
    } else {
        color = vec3(fetch(in_dir_r, half_texel).r, fetch(in_dir_g, half_texel).g, fetch(in_dir_b, half_texel).b);
    }
    out_color = vec4(color, 1.0);
}
