// Light shafts (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp): what
// the march (shafts.frag), the depth-aware block sum (block_sum.frag) and the merge into
// the HDR image (shafts_apply.frag) agree on; ambient obscurance (ao.frag, ao_upsample.frag,
// render/passes/ao_pass.hpp) uses the same helpers. Needs frame.glsl.

// A texel of an image at 1/D of the render size per axis stands for render pixel D·t + D/2
// (the middle of its D×D footprint; t itself at D = 1): the march starts at that pixel's
// surface, and the block sum and the upsampling compare that pixel's depth.
ivec2 fraction_pixel(ivec2 texel, int divisor, ivec2 last_pixel) {
    return min(divisor * texel + divisor / 2, last_pixel);
}

// The view ray through a render pixel: unit world direction, and the distance along it to
// the visible surface, capped at the medium's far distance (the sky, reverse-Z 0, is there).
// The near-plane point (reverse-Z 1, view depth b) is b from the eye in view depth, and
// depth along the ray scales with view depth, so the surface at reverse-Z Z (view depth b/Z)
// is |p_near − eye| / Z away: exact, no unprojection of a far point (no w → 0).
struct ViewRay {
    vec3 origin;
    vec3 direction;
    float distance;
};
// `at`: a position in render pixels (a pixel's centre is pixel + ½; a foveated inset's
// pixels fall between the field's).
ViewRay view_ray_at(uint eye, vec2 at, vec2 render_extent, float z, float far_m) {
    vec2 ndc = at / render_extent * 2.0 - 1.0;
    vec3 origin = frame.eyes[eye].position.xyz;
    vec3 to_near = eye_to_near_plane(eye, ndc);
    float near_distance = length(to_near);
    ViewRay ray;
    ray.origin = origin;
    ray.direction = to_near / near_distance;
    ray.distance = z > near_distance / far_m ? near_distance / z : far_m;  // also NaN depth → far
    return ray;
}
ViewRay view_ray(uint eye, ivec2 pixel, vec2 render_extent, float z, float far_m) {
    return view_ray_at(eye, vec2(pixel) + 0.5, render_extent, z, far_m);
}

// Two representative pixels see one surface when their view depths (b/Z; the sky and
// everything beyond the medium's end count as its far distance) are within this fraction
// of the larger: render/passes/block_sum_pass.hpp kBlockSumSameSurface.
float linear_depth(uint eye, float z, float far_m) {
    float b = frame.eyes[eye].projection[3][2];
    return z > b / far_m ? b / z : far_m;
}
bool same_surface(float depth_a, float depth_b, float fraction) {
    return abs(depth_a - depth_b) <= fraction * max(depth_a, depth_b);
}

// The interleaved estimates below full size travel packed (render/passes/shafts_pass.hpp
// kShaftsLightFormat, ao_pass.hpp kAoPackedFormat): the estimate (x) and its representative
// pixel's view depth (y) as the two halves of one 32-bit texel, so an upsample reads four
// corners' both by one gather of 4 bytes a texel (two gathers of an RGBA16F image, or four
// estimates and four render-size depths, cost lavapipe more). Half floats hold a view depth
// to 1 part in 2048, far inside the 10 % same-surface test, up to 65504 m (ambient
// obscurance clamps its far distance there).
const float kPackedFarM = 65504.0;  // the largest half float
uint pack_estimate(float value, float depth) { return packHalf2x16(vec2(value, depth)); }
vec2 unpack_estimate(uint texel) { return unpackHalf2x16(texel); }

// The block sum's window along one axis (block_sum.frag, packed_sum_x.frag, packed_sum_y.frag):
// the M texels around `at`, shifted to stay inside the rendered span, so it holds each
// residue mod M exactly once (as a fixed block would, without the blocks' seams).
ivec2 block_window(int at, int span, int block) {
    int start = clamp(at - (block - 1) / 2, 0, max(span - block, 0));
    return ivec2(start, min(start + block, span));
}

// x / y of a (value · weight, weight) pair (0 without weight).
float ratio_of(vec2 v) { return v.y > 0.0 ? v.x / v.y : 0.0; }
// The depth-aware blend of four estimates whose representative view depths are `depths`.
float depth_aware_blend(vec4 values, vec4 depths, vec4 weights, float pixel_depth, float same_fraction) {
    float sum = 0.0;
    float total = 0.0;
    float nearest = 0.0;
    float nearest_gap = 1e30;
    for (int i = 0; i < 4; ++i) {
        float gap = abs(depths[i] - pixel_depth);
        if (gap < nearest_gap) {
            nearest_gap = gap;
            nearest = values[i];
        }
        if (same_surface(depths[i], pixel_depth, same_fraction)) {
            sum += weights[i] * values[i];
            total += weights[i];
        }
    }
    return total > 1e-6 ? sum / total : nearest;
}
// Packed estimates (pack_estimate; the light shafts', ambient obscurance's below full size)
// upsampled depth-aware to a render pixel: the bilinear weights of the four nearest texels,
// each only if its representative pixel sees this pixel's surface, else the texel of the
// nearest depth alone, so nothing leaks across a silhouette from the surface behind or in
// front. `at`: a position in render pixels (pixel + ½ at a pixel's centre, between pixels
// for a foveated inset's); `extent`: the rendered part of the estimates' image. One gather
// reads the four corners' values and depths (`texel_scale`: 1 / the image's size).
// The gather's 2×2 footprint stays inside the rendered part: where the per-texel reads
// would clamp a corner onto its neighbour (before the first texel centre, past the last,
// or an image one texel wide), that neighbour takes the axis's whole weight and the
// footprint's other texel is left out (it may lie beyond the rendered part, undefined at a
// render scale below 1), so the result is the per-texel blend's.
float upsampled_packed_estimate_at(usampler2DArray estimates, vec2 texel_scale, vec2 at, float pixel_depth, uint eye,
                                   int divisor, ivec2 extent, float same_fraction) {
    vec2 f = (at - 0.5 - float(divisor / 2)) / float(divisor);
    ivec2 base = ivec2(floor(f));
    vec2 w = f - vec2(base);
    bvec2 before = lessThan(base, ivec2(0));
    bvec2 past = greaterThanEqual(base, extent - 1);
    bvec2 narrow = lessThan(extent, ivec2(2));
    bvec2 first_only = bvec2(before.x || (past.x && narrow.x), before.y || (past.y && narrow.y));
    bvec2 second_only = bvec2(past.x && !narrow.x, past.y && !narrow.y);
    base = clamp(base, ivec2(0), max(extent - 2, ivec2(0)));
    w = mix(mix(w, vec2(0.0), first_only), vec2(1.0), second_only);
    vec4 weights = vec4((1.0 - w.x) * (1.0 - w.y), w.x * (1.0 - w.y), (1.0 - w.x) * w.y, w.x * w.y);
    vec3 uv = vec3((vec2(base) + 1.0) * texel_scale, float(eye));
    // textureGather's order is (i0, j1), (i1, j1), (i1, j0), (i0, j0); corner i is at
    // base + (i & 1, i >> 1).
    uvec4 texels = textureGather(estimates, uv, 0).wzxy;
    vec2 c0 = unpack_estimate(texels.x), c1 = unpack_estimate(texels.y);
    vec2 c2 = unpack_estimate(texels.z), c3 = unpack_estimate(texels.w);
    vec4 values = vec4(c0.x, c1.x, c2.x, c3.x);
    vec4 depths = vec4(c0.y, c1.y, c2.y, c3.y);
    bvec4 left_out = bvec4(second_only.x || second_only.y, first_only.x || second_only.y,
                           second_only.x || first_only.y, first_only.x || first_only.y);
    values = mix(values, vec4(0.0), left_out);
    depths = mix(depths, vec4(1e35), left_out);  // never this surface, never the nearest
    return depth_aware_blend(values, depths, weights, pixel_depth, same_fraction);
}
