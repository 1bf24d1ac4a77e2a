// The block sum of packed texels, second axis (sections 4.5 and 4.6 of the algorithms
// digest; render/passes/block_sum_pass.hpp, BlockSumTexels::Packed): the depth-aware window sum
// over M of packed_sum_x.frag's (Σ estimate, Σ weight, depth) texels along y, silhouettes
// found by the depths they carry, and then the estimate itself, Σ estimate / Σ weight,
// packed with the centre's depth (shafts.glsl pack_estimate) for the upsample's one gather
// (shafts_apply.frag, ao_upsample.frag; packed_sum_y.frag) or, with PACKED_SUM_TO_VALUE_WEIGHT,
// as (estimate, weight 1) floats for a reader at full size that wants no depth (ambient
// obscurance's forward pass; packed_sum_y_value_weight.frag).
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
layout(set = 0, binding = 1) uniform sampler2DArray source;  // packed_sum_x.frag's sums
#ifdef PACKED_SUM_TO_VALUE_WEIGHT
layout(location = 0) out vec2 out_estimate;
#else
layout(location = 0) out uint out_estimate;
#endif

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 window = block_window(texel.y, int(params.extent.y), kBlock);
    float centre_depth = texelFetch(source, ivec3(texel, eye), 0).z;
    vec2 sum = vec2(0.0);
    for (int i = window.x; i < window.y; ++i) {
        vec3 sums = texelFetch(source, ivec3(texel.x, i, eye), 0).xyz;
        if (i == texel.y || same_surface(sums.z, centre_depth, params.same_fraction)) sum += sums.xy;
    }
#ifdef PACKED_SUM_TO_VALUE_WEIGHT
    out_estimate = vec2(ratio_of(sum), 1.0);
#else
    out_estimate = pack_estimate(ratio_of(sum), centre_depth);
#endif
}
