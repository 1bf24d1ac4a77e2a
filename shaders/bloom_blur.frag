#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Bloom, steps 2 and 3 (section 4.2): the separable Gaussian, one 1-D pass per axis, on
// the ¼-size bright image of each eye (its own layer; taps are clamped to the rendered
// part, so no eye and no stale texel is ever read). Every tap is one bilinear fetch (the
// digest: "bilinear fetches serve fractional positions"), clamped to 1/256 texel short of
// the last rendered texel's centre along both axes: at the centre the sampler would also
// read the texel beyond with weight 0, and beyond the rendered part the image is undefined
// at a lower render scale (0 · NaN = NaN: the NaN of a scale-0.5 frame). The last texel
// thereby mixes 1/256 of its neighbour in. Two tap schemes:
// - uniform: N taps one texel apart, x_i = i − (N−1)/2, weights w(x_i) normalised to sum 1
//   (the digest's Σ L(X−i) w(i); beyond ±(N−1)/2 texels the Gaussian is cut off);
// - importance-sampled: x_k = σ'·Φ⁻¹((k + ½)/N), every weight 1/N — the taps follow the
//   Gaussian's CDF, so they span the whole kernel, dense where it is large; fractional
//   positions are served by the bilinear fetch. That interpolation is itself a
//   blur: at fraction f it spreads a tap over two texels with variance f(1 − f), 1/6 texel²
//   averaged over f, which adds to the Gaussian's. So the taps follow σ'² = σ² − 1/6 and the
//   result has variance σ²; where σ² ≤ 1/6 (under 0.41 texel) no σ' is left and the pixel
//   takes the uniform taps, which sit on texels for an odd N.
// The second (vertical) pass scales by the bloom's strength, so its output is what the
// composite adds.
#include "frame.glsl"
#include "bloom.glsl"

layout(constant_id = 0) const uint kTaps = 9;
layout(constant_id = 1) const bool kImportance = true;
layout(constant_id = 2) const uint kAxis = 0;  // 0: x, 1: y
// The linear interpolation's variance, texel², averaged over the fraction: ∫₀¹ f(1 − f) df.
const float kInterpolationVariance = 1.0 / 6.0;

layout(push_constant) uniform Params {
    uint eye_base;
    float sigma_deg;
    float strength;  // 1 for the first pass
    uint pad;
    uvec2 render_extent;  // the rendered part of the full-size render images
} params;
layout(set = 0, binding = 1) uniform sampler2DArray source;
layout(location = 0) out vec4 out_color;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    uvec2 extent = bloom_extent(params.render_extent);
    vec4 t = frame.eyes[eye].tan_fov;  // left, right, up, down
    float sigma = kAxis == 0 ? sigma_texels(params.sigma_deg, t.x, t.y, extent.x)
                             : sigma_texels(params.sigma_deg, t.w, t.z, extent.y);
    sigma = max(sigma, 1e-6);  // σ → 0: every tap at the centre (identity)
    ivec2 here = ivec2(gl_FragCoord.xy);
    const float kEdge = 1.0 / 256.0;
    vec2 last = vec2(extent) - 1.0 - kEdge;  // the last rendered texel (centre coordinates), 1/256 short
    vec2 texel_scale = 1.0 / vec2(textureSize(source, 0).xy);
    vec2 at = min(vec2(here), last);  // this texel (the other axis keeps it)
    vec3 sum = vec3(0.0);
    float weight_sum = 0.0;
    // Uniform weights relative to the centre tap's (x = 0, or ±½ for an even N), so a σ far
    // below a texel still leaves the centre taps with weight 1 (no 0/0).
    float centre_sq = kTaps % 2 == 1 ? 0.0 : 0.25;
    float sigma_sq_taps = sigma * sigma - kInterpolationVariance;
    bool importance = kImportance && sigma_sq_taps > 0.0;
    float sigma_taps = sqrt(max(sigma_sq_taps, 0.0));
    for (uint k = 0; k < kTaps; ++k) {
        float x, w;
        if (importance) {
            x = sigma_taps * sqrt(2.0) * erfinv(2.0 * (float(k) + 0.5) / float(kTaps) - 1.0);
            w = 1.0;
        } else {
            x = float(k) - 0.5 * float(kTaps - 1);
            w = exp(-(x * x - centre_sq) / (2.0 * sigma * sigma));
        }
        // Clamped to the edge of this eye's image (max before min: with one rendered texel
        // `last` is −1/256, which the clamp-to-edge sampler reads as texel 0).
        at[kAxis] = min(max(float(here[kAxis]) + x, 0.0), last[kAxis]);
        sum += w * textureLod(source, vec3((at + 0.5) * texel_scale, float(eye)), 0.0).rgb;
        weight_sum += w;
    }
    // weight_sum ≥ 1 (the centre tap's weight, or N equal ones); the clamp keeps a huge
    // strength from overflowing the half-float glare to Inf.
    out_color = vec4(min(sum * (params.strength / weight_sum), vec3(kMaxGlare)), 0.0);
}
