#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Bloom, step 1 (section 4.2 of the digest): the part of each render pixel above the
// threshold, averaged over its 4×4 block into one ¼-size texel (per eye: one layer each,
// so no eye's light reaches the other). The threshold is on 4.1's relative luminance
// Y_r = α·Y/Y' with the adapted Y' the composite maps with; without tone mapping on the
// absolute luminance Y = 0.176 R + 0.812 G + 0.010 B (display white = 1). A pixel keeps
// its colour scaled by (Y_r − threshold)/Y_r: only the energy above the threshold glows,
// and a pixel crossing it brightens smoothly (no popping).
#include "bloom.glsl"
#include "tonemap.glsl"

layout(constant_id = 0) const bool kToneMap = false;

layout(push_constant) uniform Params {
    uint eye_base;
    float threshold;
    float key;            // α (tone mapping only)
    uint pad;
    uvec2 render_extent;  // the rendered part of hdr_color
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2D exposure;  // y: adapted Y' (1×1); tone mapping only
layout(location = 0) out vec4 out_bright;

vec3 above_threshold(vec3 rgb, float luminance_scale) {
    float relative = luminance_scale * dot(rgb, kLuminanceRow);
    return rgb * (max(relative - params.threshold, 0.0) / max(relative, 1e-30));
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    // Y_r = α · Y_xyz / Y' = q · (0.176 R + 0.812 G + 0.010 B), q = α / (0.176 · Y') (tonemap.glsl).
    float scale = kToneMap ? tone_map_factor(max(texelFetch(exposure, ivec2(0), 0).y, 1e-30), params.key) : 1.0;
    ivec2 base = ivec2(gl_FragCoord.xy) * int(kBloomDivisor);
    ivec2 extent = ivec2(params.render_extent);
    vec3 sum = vec3(0.0);
    for (int y = 0; y < int(kBloomDivisor); ++y) {
        for (int x = 0; x < int(kBloomDivisor); ++x) {
            ivec2 p = base + ivec2(x, y);
            if (p.x >= extent.x || p.y >= extent.y) continue;
            sum += above_threshold(sanitize_radiance(texelFetch(hdr_color, ivec3(p, eye), 0).rgb), scale);
        }
    }
    out_bright = vec4(sum / float(kBloomDivisor * kBloomDivisor), 0.0);
}
