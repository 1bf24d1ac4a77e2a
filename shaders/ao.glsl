// Ambient obscurance, the estimate (section 4.6 of the algorithms digest; render/passes/ao_pass.hpp).
// The digest's O(s) = (1/π) ∫ μ(d) cos⁺θ dω with μ(d) = (d/R)^α below R, 1 beyond, is the
// surface's accessibility A (1: open sky; the ambient term is multiplied by it); the
// obscurance 1 − A is what the tests and the tradeoff report. On the depth buffer as a
// height field (ao_depth, the prepass), the point s and its normal reconstructed from it.
//
// Containment (the default): 1 − μ(d) = ∫_0^R μ'(r) [r > d] dr, and under the test's
// assumption — at most one surface crossing within R — "r > d" is "the point at r along ω
// lies behind the visible depth at the pixel it projects to". So
//   1 − A = (1/π) ∫ cos⁺θ ∫_0^R μ'(r) [x + rω behind the depth] dr dω,
// estimated with ω cosine-distributed (pdf cos θ/π) and r by μ (pdf μ'(r) = α r^{α−1}/R^α
// on [0, R], which integrates to 1: r = R·u^{1/α}): the importance sampling by μ makes the
// estimate the plain fraction of the points that are behind the depth.
// Ray march (the accuracy reference): along each cosine-distributed ω, kCoarseSteps even
// steps to R, then kBinarySteps halvings of the first step that ends behind the depth:
// A = mean μ(d) (1 where no step is behind).
//
// The samples: K = max(N/M², 1) per texel. Interleaved: texel (x mod M, y mod M) = j takes
// the samples j, j + M², j + 2M², … of one K·M²-point stratified set (Hammersley in u₁,
// radical inverses in bases 2 and 3), so the block sum over M×M texels sees all of them;
// identical: every texel takes j = 0's (banding); independent: K hashed points per texel
// (noise). The stratified set is a table the CPU fills once (`AoKernel`,
// render/passes/ao_kernel.hpp: direction around the normal and r/R), and a point is
// projected from the surface point's and its tangent frame's clip coordinates (ClipFrame):
// a sample costs its depth test, not a radical inverse, a sine, a power and a matrix
// product (measured 2.2× faster at N 64). Output (A, weight 1) for block_sum.frag.
//
// With AO_BLEEDING (ao_bleeding.frag; the scene's indirect "bleeding") the same samples
// also gather the digest's I(s) = (1/π) ∫ (1 − μ(d)) L_r(o) cos⁺θ dω, which the same
// importance sampling estimates as the mean over the samples of [occluded] · L(occluder):
// the occluder is the visible surface at the pixel the point projects to, and its L the
// previous frame's HDR colour there (ao_history: rgb and view depth, ao_pass.hpp),
// reprojected through the previous view-projection. Where the reprojected depth disagrees
// with the history's by more than kDisocclusion (that surface was hidden or off-screen a
// frame ago, or there is no previous frame) the sample counts as disoccluded: its share
// goes to the cheap indirect instead (forward.frag). Output location 1: (Σ L / K, disoccluded / K).
#include "frame.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const uint kSamples = 16;  // N
layout(constant_id = 1) const uint kBlock = 4;     // M
layout(constant_id = 2) const uint kPattern = 0;   // 0 interleaved, 1 independent, 2 identical
layout(constant_id = 3) const int kDivisor = 1;    // this image is 1/kDivisor of the render size
layout(constant_id = 4) const uint kMethod = 0;    // 0 containment, 1 ray march

const uint kCoarseSteps = 8u;
const float kAoSlopeBias = 1.0;  // pixels of the surface's depth slope a point may be behind and still be open
const uint kBinarySteps = 5u;

layout(push_constant) uniform Params {
    uint eye_base;
    float radius;      // R, metres
    float alpha;       // α
    float inv_alpha;   // 1/α
    float bias_radius; // a point counts as behind when more than max(this·R, bias_depth·depth) behind
    float bias_depth;
    float far_m;       // depths beyond (and the sky) count as this far
    uint pad;
    uvec2 render_extent;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray depth;
layout(location = 0) flat in vec3 in_to_near_origin;  // ao.vert: eye → near-plane point, affine in the pixel
layout(location = 1) flat in vec3 in_to_near_per_x;
layout(location = 2) flat in vec3 in_to_near_per_y;
layout(location = 3) flat in vec3 in_eye_position;
layout(set = 0, binding = 3, std140) uniform AoKernel {
    vec4 points[1024];  // kAoKernelCapacity: xyz the direction around +z (the normal), w r/R
} kernel;
#ifdef AO_PACKED
// Below full size: packed with the representative pixel's view depth for the block sum and
// the upsample (shafts.glsl pack_estimate; the depth clamped to half-float range, beyond
// which everything counts as one far surface).
layout(location = 0) out uint out_packed;
void write_accessibility(float a, float view_depth) { out_packed = pack_estimate(a, min(view_depth, kPackedFarM)); }
#else
layout(location = 0) out vec2 out_accessibility;
void write_accessibility(float a, float view_depth) { out_accessibility = vec2(a, 1.0); }
#endif
#ifdef AO_BLEEDING
layout(set = 0, binding = 2) uniform sampler2DArray history;  // previous frame: (rgb, view depth)
layout(location = 1) out vec4 out_bleeding;
const float kDisocclusion = 0.05;  // relative view-depth disagreement that marks a disocclusion

// The previous frame's colour of the visible surface point y, or a = −1: disoccluded.
vec4 previous_colour(uint eye, vec3 y) {
    vec4 clip = frame.previous_view_projection[eye] * vec4(y, 1.0);
    if (!(clip.w > 1e-6)) return vec4(0.0, 0.0, 0.0, -1.0);
    vec2 uv = (clip.xy / clip.w) * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) return vec4(0.0, 0.0, 0.0, -1.0);
    vec4 h = texelFetch(history, ivec3(ivec2(uv * vec2(params.render_extent)), eye), 0);
    bool same = h.a > 0.0 && abs(h.a - clip.w) <= kDisocclusion * clip.w;
    return same ? vec4(max(h.rgb, vec3(0.0)), 1.0) : vec4(0.0, 0.0, 0.0, -1.0);
}
#endif

// A 32-bit hash (PCG's output permutation) → [0, 1): the independent pattern's points.
float hash01(uvec3 v) {
    uint h = v.x * 747796405u + v.y * 2891336453u + v.z * 277803737u;
    h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
    return float((h >> 22u) ^ h) * (1.0 / 4294967296.0);
}

// The independent pattern's point i of a texel, as a kernel point (direction, r/R): the
// same mapping as render/passes/ao_kernel.cpp, from hashed u.
vec4 independent_point(ivec2 texel, uint eye, uint i) {
    uvec3 key = uvec3(uvec2(texel), eye * 4096u + i * 3u);
    vec3 u = vec3(hash01(key), hash01(key + uvec3(0u, 0u, 1u)), hash01(key + uvec3(0u, 0u, 2u)));
    float phi = 2.0 * PI * u.x;
    float sin_theta = sqrt(u.y);
    return vec4(cos(phi) * sin_theta, sin(phi) * sin_theta, sqrt(max(1.0 - u.y, 0.0)),
                pow(max(u.z, 1e-7), params.inv_alpha));
}

// The visible surface's world point at a render pixel: along the eye's ray through the
// pixel centre (ao.vert's affine near-plane vector; shafts.glsl view_ray_at's distance rule,
// the sky and NaN at far_m).
vec3 surface_point(uint eye, ivec2 pixel, out float z) {
    ivec2 p = clamp(pixel, ivec2(0), ivec2(params.render_extent) - 1);
    z = texelFetch(depth, ivec3(p, eye), 0).r;
    vec3 to_near = in_to_near_origin + (float(p.x) + 0.5) * in_to_near_per_x + (float(p.y) + 0.5) * in_to_near_per_y;
    float near_distance = length(to_near);
    float distance = z > near_distance / params.far_m ? near_distance / z : params.far_m;
    return in_eye_position + to_near * (distance / near_distance);
}

// The height field's normal: the difference to the neighbour on each axis whose depth is
// nearer the centre's (one-sided at a silhouette, so a foreground edge does not tilt the
// background's normal; at the image's edge the one inside), turned toward the eye.
vec3 axis_difference(uint eye, ivec2 pixel, ivec2 step, vec3 centre, vec3 to_eye) {
    float z;
    ivec2 last = ivec2(params.render_extent) - 1;
    bool has_next = all(lessThanEqual(pixel + step, last)), has_previous = all(greaterThanEqual(pixel - step, ivec2(0)));
    vec3 next = surface_point(eye, pixel + step, z), previous = surface_point(eye, pixel - step, z);
    float c = dot(centre, to_eye);
    bool take_next = has_next && (!has_previous || abs(dot(next, to_eye) - c) < abs(dot(previous, to_eye) - c));
    return take_next ? next - centre : centre - previous;
}

// `slope`: the larger change of distance along the view ray per pixel of the two axes.
vec3 surface_normal(uint eye, ivec2 pixel, vec3 centre, vec3 to_eye, out float slope) {
    vec3 dx = axis_difference(eye, pixel, ivec2(1, 0), centre, to_eye);
    vec3 dy = axis_difference(eye, pixel, ivec2(0, 1), centre, to_eye);
    slope = max(abs(dot(dx, to_eye)), abs(dot(dy, to_eye)));
    vec3 n = cross(dx, dy);
    float len = length(n);
    n = len > 0.0 ? n / len : to_eye;  // degenerate (a one-pixel image or a sliver): face the eye
    return dot(n, to_eye) < 0.0 ? -n : n;
}

// The surface point x and its tangent frame (t₁, t₂, n scaled by R) in the eye's clip
// coordinates: a point x + R·(v.x t₁ + v.y t₂ + v.z n) is
// at origin + basis · v (clip coordinates are linear in the point), so a sample costs three
// multiply-adds of a vec4, not a matrix product of uniforms.
struct ClipFrame {
    vec4 origin;
    mat3x4 basis;
};

// Whether the point at v (in units of R, in the tangent frame) lies behind the visible
// depth at the pixel it projects to (the height field: everything behind a visible surface
// counts as inside it). Points behind the eye, outside the image or over the sky are open.
bool behind_depth(uint eye, ClipFrame f, vec3 v, float bias, out ivec2 pixel) {
    pixel = ivec2(0);
    vec4 clip = f.origin + f.basis * v;
    if (!(clip.w > 1e-6)) return false;
    vec2 uv = (clip.xy / clip.w) * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThanEqual(uv, vec2(1.0)))) return false;
    pixel = ivec2(uv * vec2(params.render_extent));
    float stored = linear_depth(eye, texelFetch(depth, ivec3(pixel, eye), 0).r, params.far_m);
    return clip.w > stored + bias;  // clip.w is the point's view depth
}

bool behind_depth(uint eye, ClipFrame f, vec3 v, float bias) {
    ivec2 pixel;
    return behind_depth(eye, f, v, bias, pixel);
}

float mu(float d) { return pow(clamp(d / params.radius, 0.0, 1.0), params.alpha); }

// Distance to the first crossing of the height field along the unit direction d (tangent
// frame) within R, or R (none).
float marched_distance(uint eye, ClipFrame f, vec3 d, float bias) {
    float step_length = 1.0 / float(kCoarseSteps);  // in units of R
    float free_t = 0.0, hit_t = 1.0;
    bool hit = false;
    for (uint s = 1u; s <= kCoarseSteps && !hit; ++s) {
        float t = step_length * float(s);
        if (behind_depth(eye, f, d * t, bias)) {
            hit = true;
            hit_t = t;
        } else {
            free_t = t;
        }
    }
    if (!hit) return params.radius;
    for (uint b = 0u; b < kBinarySteps; ++b) {
        float mid = 0.5 * (free_t + hit_t);
        if (behind_depth(eye, f, d * mid, bias)) hit_t = mid;
        else free_t = mid;
    }
    return 0.5 * (free_t + hit_t) * params.radius;
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 pixel = fraction_pixel(texel, kDivisor, ivec2(params.render_extent) - 1);
    float z;
    vec3 x = surface_point(eye, pixel, z);
    float view_depth = linear_depth(eye, z, params.far_m);
#ifdef AO_BLEEDING
    out_bleeding = vec4(0.0);
#endif
    if (!(view_depth < params.far_m)) {  // the sky (and NaN): nothing to occlude
        write_accessibility(1.0, view_depth);
        return;
    }
    vec3 to_eye = normalize(in_eye_position - x);
    float slope;
    vec3 n = surface_normal(eye, pixel, x, to_eye, slope);
    // A branch-free orthonormal basis around n (Duff et al. 2017).
    float sign_z = n.z >= 0.0 ? 1.0 : -1.0;
    float a = -1.0 / (sign_z + n.z);
    float b = n.x * n.y * a;
    vec3 t1 = vec3(1.0 + sign_z * n.x * n.x * a, sign_z * b, -sign_z * n.x);
    vec3 t2 = vec3(b, sign_z + n.y * n.y * a, -n.y);
    // The depth buffer holds each pixel's depth at its centre: a point just above a sloped
    // surface may project to where the surface is up to half a pixel's change nearer.
    // Slope-scaled, as a shadow map's bias (kept within R, so a steep silhouette's jump
    // does not switch the test off).
    float bias = max(max(params.bias_radius * params.radius, params.bias_depth * view_depth),
                     min(kAoSlopeBias * slope, 0.5 * params.radius));

    uint cells = kBlock * kBlock;
    uint per_texel = max(kSamples / cells, 1u);
    uint j = kPattern == 0u ? uint(texel.y % int(kBlock)) * kBlock + uint(texel.x % int(kBlock)) : 0u;
    mat4 view_projection = frame.eyes[eye].view_projection;
    ClipFrame clip_frame = ClipFrame(view_projection * vec4(x, 1.0),
                                     mat3x4(view_projection * vec4(t1 * params.radius, 0.0),
                                            view_projection * vec4(t2 * params.radius, 0.0),
                                            view_projection * vec4(n * params.radius, 0.0)));
    float sum = 0.0;
    vec4 bled = vec4(0.0);  // (Σ L of occluders seen a frame ago, disoccluded count)
    for (uint i = 0u; i < per_texel; ++i) {
        vec4 point = kPattern == 1u ? independent_point(texel, eye, i) : kernel.points[i * cells + j];
        if (kMethod == 0u) {
            ivec2 at;
            bool occluded = behind_depth(eye, clip_frame, point.xyz * point.w, bias, at);
            sum += occluded ? 0.0 : 1.0;
#ifdef AO_BLEEDING
            if (occluded) {
                float occluder_z;
                vec3 y = surface_point(eye, at, occluder_z);
                vec4 c = previous_colour(eye, y);
                bled += c.a > 0.0 ? vec4(c.rgb, 0.0) : vec4(0.0, 0.0, 0.0, 1.0);
            }
#endif
        } else {
            sum += mu(marched_distance(eye, clip_frame, point.xyz, bias));
        }
    }
    write_accessibility(sum / float(per_texel), view_depth);
#ifdef AO_BLEEDING
    out_bleeding = min(bled / float(per_texel), vec4(65504.0));
#endif
}
