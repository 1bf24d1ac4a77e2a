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
// Packed (shafts.glsl pack_estimate): Σ V ∫ e^{−σ_t l} dl in metres (weight 1), and the view
// depth of the texel's representative pixel, which the block sum and the upsampling compare
// instead of fetching the depth again.
layout(location = 0) out uint out_lit;

// The sun's visibility along one view ray, at distance t from its origin: one nearest tap
// of the cascade that serves the point's view depth (along eye 0's axis, as the forward
// pass picks it, so both eyes agree), with the cascade's depth bias; beyond the last
// cascade or outside its map, lit; the light's shadow strength as in shadow_sampling.glsl.
// Everything the tap needs is affine in t — the view depth, and each cascade's clip
// position (C·(o + t·d) = C·o + t·C·d, exact for any matrix) — so the ray precomputes it
// once and a sample costs a multiply-add per quantity, not a matrix product (the march
// runs this N/M² times per texel). Branch-free cascade choice (the number of splits
// nearer than the point), no dynamic indexing of arrays (selects), and no return inside
// the march's loop: lavapipe pays for divergent loops, early returns and spilled arrays.
// The cascades are orthographic (render/shadow_cascades.cpp): clip w is 1 at every point, so
// the march keeps xyz only and never divides.
struct RayCascades {
    vec3 base0, base1, base2, base3;  // cascade c's light clip position at t = 0
    vec3 step0, step1, step2, step3;  // … and its change per metre along the ray
    float depth_at0, depth_per_t;     // view depth along eye 0's axis: depth_at0 + t · depth_per_t
    vec4 bias;                        // per cascade: the depth bias in light-clip units
    vec4 used;                        // 1 for the `count` cascades that exist
    int set, count;
};

vec3 pick(vec3 v0, vec3 v1, vec3 v2, vec3 v3, int c) { return c == 0 ? v0 : c == 1 ? v1 : c == 2 ? v2 : v3; }

RayCascades ray_cascades(ViewRay ray, int set, int count) {
    RayCascades r;
    vec4 o = vec4(ray.origin, 1.0), d = vec4(ray.direction, 0.0);
    int first = set * count;
    // Unused cascades (c >= count) are never tapped; their matrices are read in range.
    r.base0 = (frame.shadows.cascades[min(first + 0, 7)] * o).xyz;
    r.step0 = (frame.shadows.cascades[min(first + 0, 7)] * d).xyz;
    r.base1 = (frame.shadows.cascades[min(first + 1, 7)] * o).xyz;
    r.step1 = (frame.shadows.cascades[min(first + 1, 7)] * d).xyz;
    r.base2 = (frame.shadows.cascades[min(first + 2, 7)] * o).xyz;
    r.step2 = (frame.shadows.cascades[min(first + 2, 7)] * d).xyz;
    r.base3 = (frame.shadows.cascades[min(first + 3, 7)] * o).xyz;
    r.step3 = (frame.shadows.cascades[min(first + 3, 7)] * d).xyz;
    r.depth_at0 = -(frame.eyes[0].view * o).z;
    r.depth_per_t = -(frame.eyes[0].view * d).z;
    r.bias = frame.shadows.filtering.x * frame.shadows.texel[set] * frame.shadows.depth_per_metre[set] +
             kCascadeDepthQuantum;
    r.used = vec4(lessThan(ivec4(0, 1, 2, 3), ivec4(count)));
    r.set = set;
    r.count = count;
    return r;
}

float sun_visibility(RayCascades r, float t) {
    float view_depth = r.depth_at0 + t * r.depth_per_t;
    // 1 for each of the `count` cascades that ends before the point (unused split_far masked).
    int c = int(dot(step(frame.shadows.split_far, vec4(view_depth)) * r.used, vec4(1.0)) + 0.5);
    if (c >= r.count) return 1.0;
    vec3 ndc = pick(r.base0, r.base1, r.base2, r.base3, c) + t * pick(r.step0, r.step1, r.step2, r.step3, c);
    vec2 uv = ndc.xy * 0.5 + 0.5;
    bool inside = all(greaterThanEqual(uv, vec2(0.0))) && all(lessThanEqual(uv, vec2(1.0))) && ndc.z <= 1.0;
    float bias = dot(r.bias, vec4(equal(ivec4(0, 1, 2, 3), ivec4(c))));
    float stored = textureLod(shadow_map, vec3(uv, float(r.set * r.count + c)), 0.0).r;
    return inside && ndc.z - bias > stored ? 1.0 - frame.shadows.params.z : 1.0;
}

// ∫_0^dl e^{−σ_t l} dl, finite for σ_t = 0 (dl) and for any density: a stratum's
// transmittance integral from its near end; the stratum k·dl further along has e^{−σ_t k dl}
// of it, which the march carries as a running product.
float stratum_transmittance(float dl) {
    float x = params.sigma_t * dl;
    return x < 1e-3 ? dl * (1.0 - 0.5 * x) : (1.0 - exp(-x)) / params.sigma_t;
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
    RayCascades cascades = ray_cascades(ray, set, count);
    float transmittance = stratum_transmittance(dl);  // of stratum k: × e^{−σ_t dl} per stratum
    float decay = exp(-params.sigma_t * dl);
    float lit = 0.0;  // Σ V · ∫ e^{−σ_t l} dl over the strata
    for (uint k = 0u; k < strata; ++k) {
        float at = kPattern == 1u ? hash01(uvec3(uvec2(texel), eye * 1024u + k)) : offset;
        lit += sun_visibility(cascades, (float(k) + at) * dl) * transmittance;
        transmittance *= decay;
    }
    out_lit = pack_estimate(min(lit, kMaxRadiance), linear_depth(eye, z, params.far_m));
}
