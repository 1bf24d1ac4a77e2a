#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Light shafts, the march (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp).
// Single scattering of the sun in a homogeneous medium along the view ray from the eye to
// the visible surface (or the medium's far distance for the sky):
//   L_in = σ_s · E · p(θ) · Σ_k V(x(l_k)) · ∫_{stratum k} e^{−σ_t l} dl,
// of which this pass computes the sum (the lit transmittance, metres: one channel) and
// shafts_apply.frag the factor in front, per render pixel with its own direction (so the
// block sum and the upsampling never average the phase function across neighbours). The
// sum is the digest's Riemann sum over K strata of the ray, each stratum's transmittance
// integrated exactly, e^{−σ_t a}(1 − e^{−σ_t Δl})/σ_t (Δl at σ_t → 0), times the sun's
// visibility V at one point in it: exact for a lit stratum at any density, so a dense medium
// gives σ_s E p / σ_t, not the 0 that a point estimate at a stratum's middle would give once
// σ_t Δl ≫ 1. V is one nearest tap of the sun's shadow cascades (the strata average it;
// shared by both eyes); p is Henyey–Greenstein with g (shafts_apply.frag).
// Every texel makes its own estimate of its whole ray (a = 1), with K = max(N/M², 1) strata;
// the pattern picks where in each stratum it looks:
//   interleaved: texel (x mod M, y mod M) = j of the M×M block at (j + ½)/M², so the M²
//                texels of a block together look at N = K·M² evenly spaced points (N < M²:
//                M² points, the least one sample per texel gives), and block_sum.frag's
//                average over the block is the N-sample estimate; a texel the block sum
//                leaves alone at a silhouette still has an unbiased K-sample estimate;
//   independent: at a random point per texel and stratum (noise);
//   identical:   at the middle everywhere (banding).
// The extinction of the surface radiance is shafts_apply.frag's (exact, per render pixel).
#include "frame.glsl"
#include "tonemap.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const uint kSamples = 64;  // N
layout(constant_id = 1) const uint kBlock = 4;     // M
layout(constant_id = 2) const uint kPattern = 0;   // 0 interleaved, 1 independent, 2 identical
layout(constant_id = 3) const int kDivisor = 1;    // this image is 1/kDivisor of the render size

layout(push_constant) uniform Params {
    uint eye_base;
    float sigma_t;
    float far_m;
    uint pad;
    uvec2 render_extent;  // the rendered part of the render-size images
} params;
layout(set = 0, binding = 1) uniform sampler2DArray depth;
layout(set = 0, binding = 2) uniform sampler2DArray shadow_map;  // one depth layer per cascade
// (Σ V ∫ e^{−σ_t l} dl in metres, weight 1, the view depth of the texel's representative pixel,
// which the block sum and the upsampling compare instead of fetching the depth again, 0)
layout(location = 0) out vec4 out_lit;

// The sun's visibility at a point of the medium: one nearest tap of the cascade that
// serves its view depth (along eye 0's axis, as the forward pass picks it, so both eyes
// agree), with the cascade's depth bias; beyond the last cascade or outside its map, lit;
// the light's shadow strength as in shadow_sampling.glsl. Branch-free cascade choice (the
// number of splits nearer than the point) and no return inside a loop: the march runs this
// N/M² times per texel, and lavapipe pays for divergent loops and early returns.
float sun_visibility(vec3 p, int set, int count) {
    float view_depth = -(frame.eyes[0].view * vec4(p, 1.0)).z;
    // 1 for each of the `count` cascades that ends before p (unused split_far entries masked).
    vec4 nearer = step(frame.shadows.split_far, vec4(view_depth)) * vec4(lessThan(ivec4(0, 1, 2, 3), ivec4(count)));
    int c = int(dot(nearer, vec4(1.0)) + 0.5);
    if (c >= count) return 1.0;
    int layer = set * count + c;
    vec4 clip = frame.shadows.cascades[layer] * vec4(p, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    bool inside = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))) && ndc.z <= 1.0;
    float bias = frame.shadows.filtering.x * frame.shadows.texel[set][c] * frame.shadows.depth_per_metre[set][c];
    float stored = textureLod(shadow_map, vec3(uv, float(layer)), 0.0).r;
    return inside && ndc.z - bias > stored ? 1.0 - frame.shadows.params.z : 1.0;
}

// ∫_a^b e^{−σ_t l} dl, finite for σ_t = 0 (b − a) and for any density (underflows to 0).
float segment_transmittance(float a, float b) {
    float x = params.sigma_t * (b - a);
    float along = x < 1e-3 ? (b - a) * (1.0 - 0.5 * x) : (1.0 - exp(-x)) / params.sigma_t;
    return exp(-params.sigma_t * a) * along;
}

// A 32-bit hash (PCG's output permutation) → [0, 1): the independent pattern's offsets.
float hash01(uvec3 v) {
    uint h = v.x * 747796405u + v.y * 2891336453u + v.z * 277803737u;
    h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
    return float((h >> 22u) ^ h) * (1.0 / 4294967296.0);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 pixel = fraction_pixel(texel, kDivisor, ivec2(params.render_extent) - 1);
    float z = texelFetch(depth, ivec3(pixel, eye), 0).r;
    ViewRay ray = view_ray(eye, pixel, vec2(params.render_extent), z, params.far_m);

    // K strata of the ray per texel, each sampled once: at the offset this texel's
    // pattern gives it, with the stratum's transmittance integrated exactly.
    uint cells = kBlock * kBlock;
    uint strata = max(kSamples / cells, 1u);
    float offset = 0.5;  // identical
    if (kPattern == 0u) {
        uint j = uint(texel.y % int(kBlock)) * kBlock + uint(texel.x % int(kBlock));
        offset = (float(j) + 0.5) / float(cells);
    }
    float dl = ray.distance / float(strata);
    int count = int(frame.shadows.params.x + 0.5);  // 0: no cascades, every point lit
    int set = frame.shadows.sets.x > 1.5 ? int(eye) : 0;
    float lit = 0.0;  // Σ V · ∫ e^{−σ_t l} dl over the strata
    for (uint k = 0u; k < strata; ++k) {
        float at = kPattern == 1u ? hash01(uvec3(uvec2(texel), eye * 1024u + k)) : offset;
        float a = float(k) * dl;
        lit += sun_visibility(ray.origin + ray.direction * (a + at * dl), set, count) * segment_transmittance(a, a + dl);
    }
    out_lit = vec4(min(lit, kMaxRadiance), 1.0, linear_depth(eye, z, params.far_m), 0.0);
}
