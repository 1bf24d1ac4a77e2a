#version 460
#extension GL_EXT_multiview : require
// FXAA-class post filter (render/passes/fxaa_pass.cpp; docs/rendering.md "Anti-aliasing"),
// written here after the structure of Lottes' FXAA 3.11 "quality" path: find pixels on a
// luma edge, tell horizontal from vertical edges, walk along the edge both ways to its
// ends, and blend across the edge by how far the pixel is from the nearer end (plus a
// sub-pixel term for single-pixel features). It runs on the display-encoded image (luma
// of sRGB values is close to perceived contrast), per eye: each eye is its own layer and
// every read is clamped to that layer's rendered part, so no eye reads the other's pixels
// nor, at a render scale below 1, the stale texels beyond the rendered part.
layout(push_constant) uniform Draw {
    uint eye_base;
    uint pad;
    uvec2 render_extent;  // the rendered part of display_color
} draw;
layout(set = 0, binding = 1) uniform sampler2DArray display_color;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

// Lottes' defaults for the quality preset: a local contrast below both thresholds is no edge.
const float kEdgeThreshold = 0.125;     // of the neighbourhood's brightest luma
const float kEdgeThresholdMin = 0.0312; // absolute: dark noise is left alone
const float kSubpixel = 0.75;           // how much single-pixel features are softened
const int kSearchSteps = 10;
const float kStep[kSearchSteps] = float[](1.0, 1.0, 1.0, 1.5, 2.0, 2.0, 2.0, 4.0, 8.0, 8.0);

uint eye;
vec2 texel;  // 1 / image size
vec2 lo, hi; // texel-centre bounds of the rendered part, in uv

// Bilinear read at `uv`, clamped to the rendered part's texel centres (the 8-bit image
// holds finite values everywhere, so the weight-0 neighbour there contributes nothing).
vec3 colour_at(vec2 uv) { return textureLod(display_color, vec3(clamp(uv, lo, hi), float(eye)), 0.0).rgb; }
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
float luma_at(vec2 uv) { return luma(colour_at(uv)); }

void main() {
    eye = gl_ViewIndex + draw.eye_base;
    texel = 1.0 / vec2(textureSize(display_color, 0).xy);
    lo = 0.5 * texel;
    hi = (vec2(draw.render_extent) - 0.5) * texel;
    vec2 uv = (floor(gl_FragCoord.xy) + 0.5) * texel;  // this pixel's texel centre

    vec3 centre = texelFetch(display_color, ivec3(ivec2(gl_FragCoord.xy), int(eye)), 0).rgb;
    float m = luma(centre);
    float n = luma_at(uv + vec2(0, -texel.y)), s = luma_at(uv + vec2(0, texel.y));
    float w = luma_at(uv + vec2(-texel.x, 0)), e = luma_at(uv + vec2(texel.x, 0));
    float brightest = max(max(max(n, s), max(w, e)), m);
    float range = brightest - min(min(min(n, s), min(w, e)), m);
    if (range < max(kEdgeThresholdMin, brightest * kEdgeThreshold)) {
        out_color = vec4(centre, 1.0);  // a flat neighbourhood is passed through exactly
        return;
    }
    float nw = luma_at(uv + vec2(-texel.x, -texel.y)), ne = luma_at(uv + vec2(texel.x, -texel.y));
    float sw = luma_at(uv + vec2(-texel.x, texel.y)), se = luma_at(uv + vec2(texel.x, texel.y));

    // Sub-pixel term: the centre against the 3×3 low-pass, smoothstepped.
    float average = (2.0 * (n + s + w + e) + (nw + ne + sw + se)) / 12.0;
    float sub = clamp(abs(average - m) / range, 0.0, 1.0);
    sub = smoothstep(0.0, 1.0, sub);
    float sub_blend = sub * sub * kSubpixel;

    // Horizontal edge (luma changes along y) or vertical?
    float horizontal = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
    float vertical = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
    bool is_horizontal = horizontal >= vertical;
    float l_neg = is_horizontal ? n : w, l_pos = is_horizontal ? s : e;
    float grad_neg = abs(l_neg - m), grad_pos = abs(l_pos - m);
    float step_len = is_horizontal ? texel.y : texel.x;
    bool negative_side = grad_neg >= grad_pos;
    float edge_luma = 0.5 * (m + (negative_side ? l_neg : l_pos));
    float gradient = 0.25 * max(grad_neg, grad_pos);
    if (negative_side) step_len = -step_len;

    // Walk along the edge, half a texel over to its other side, until the luma there leaves the edge's.
    vec2 along = is_horizontal ? vec2(texel.x, 0.0) : vec2(0.0, texel.y);
    vec2 start = uv + (is_horizontal ? vec2(0.0, 0.5 * step_len) : vec2(0.5 * step_len, 0.0));
    vec2 p_neg = start - along, p_pos = start + along;
    float end_neg = luma_at(p_neg) - edge_luma, end_pos = luma_at(p_pos) - edge_luma;
    bool done_neg = abs(end_neg) >= gradient, done_pos = abs(end_pos) >= gradient;
    for (int i = 1; i < kSearchSteps && !(done_neg && done_pos); ++i) {
        if (!done_neg) {
            p_neg -= along * kStep[i];
            end_neg = luma_at(p_neg) - edge_luma;
            done_neg = abs(end_neg) >= gradient;
        }
        if (!done_pos) {
            p_pos += along * kStep[i];
            end_pos = luma_at(p_pos) - edge_luma;
            done_pos = abs(end_pos) >= gradient;
        }
    }
    float d_neg = is_horizontal ? uv.x - p_neg.x : uv.y - p_neg.y;
    float d_pos = is_horizontal ? p_pos.x - uv.x : p_pos.y - uv.y;
    bool neg_nearer = d_neg < d_pos;
    float span = d_neg + d_pos;
    // Only blend when the nearer end goes the other way than the centre does (the pixel is on
    // the side of the edge the end bends towards).
    bool centre_below = m - edge_luma < 0.0;
    bool correct = ((neg_nearer ? end_neg : end_pos) < 0.0) != centre_below;
    float edge_blend = correct ? 0.5 - min(d_neg, d_pos) / span : 0.0;
    float blend = max(edge_blend, sub_blend);

    vec2 offset = is_horizontal ? vec2(0.0, blend * step_len) : vec2(blend * step_len, 0.0);
    out_color = vec4(colour_at(uv + offset), 1.0);
}
