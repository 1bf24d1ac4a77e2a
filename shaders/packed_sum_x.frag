#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The block sum of packed texels, first axis (sections 4.5 and 4.6 of the algorithms digest;
// render/passes/block_sum_pass.hpp, BlockSumTexels::Packed: the light shafts', ambient
// obscurance's below full size): block_sum.frag's depth-aware window sum over M texels
// along x, on packed texels (shafts.glsl pack_estimate: the estimate, weight 1, and its
// representative pixel's view depth, which the silhouette test compares instead of
// fetching the depth image). Writes (Σ estimate, Σ weight, the centre's depth, 0) for
// packed_sum_y.frag.
#include "frame.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const int kBlock = 4;  // M

// Mirrors block_sum.frag's Params (render/passes/block_sum_pass.cpp BlockSumPush).
layout(push_constant) uniform Params {
    uint eye_base;
    float far_m;
    float same_fraction;  // render/passes/block_sum_pass.hpp kBlockSumSameSurface
    uint pad;
    uvec2 render_extent;
    uvec2 extent;         // the rendered part of these images
} params;
layout(set = 0, binding = 1) uniform usampler2DArray source;  // the estimates, packed
layout(location = 0) out vec4 out_sum;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 window = block_window(texel.x, int(params.extent.x), kBlock);
    float centre_depth = unpack_estimate(texelFetch(source, ivec3(texel, eye), 0).r).y;
    vec2 sum = vec2(0.0);
    for (int i = window.x; i < window.y; ++i) {
        vec2 estimate = unpack_estimate(texelFetch(source, ivec3(i, texel.y, eye), 0).r);
        if (i == texel.x || same_surface(estimate.y, centre_depth, params.same_fraction)) sum += vec2(estimate.x, 1.0);
    }
    out_sum = vec4(sum, centre_depth, 0.0);
}
