#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The interleaved-sampling block sum (section 4.5 of the algorithms digest;
// render/passes/block_sum_pass.hpp), one axis per pass (separable: 2M taps, not M²).
// Input texels hold (x: an estimate times its weight, y: the weight; the light shafts'
// march writes weight 1); the output holds the same sums over a window of M texels along
// the axis. All four channels are summed alike (an RGBA image — ambient obscurance's colour
// bleeding — gets the same texels as the (value, weight) image of the same effect, so that
// one's weight divides both; an RG image drops z and w). The window is the M texels around this one, shifted to stay inside the
// rendered part, so it holds each residue mod M exactly once (as a fixed block would,
// without the blocks' seams); after both axes every texel has each of the M² interleaved
// sample sets once, and Σ x / Σ y is the estimate over all of them. A texel whose
// representative depth differs from the centre's (another surface: a silhouette) is left
// out, value and weight together, so the division averages over this surface's texels only;
// the centre itself always counts.
#include "frame.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const int kBlock = 4;     // M
layout(constant_id = 1) const bool kAxisY = false;
layout(constant_id = 2) const int kDivisor = 1;   // the images are 1/kDivisor of the render size
// The source texels carry their representative pixel's view depth in z (the light shafts'):
// compared from there, not fetched from the depth image, and the centre's is kept, not summed.
layout(constant_id = 3) const bool kDepthInZ = false;
// The second axis writes the estimate itself, Σx / Σy, with weight 1 (the light shafts':
// their merge then reads it from one channel by a gather; shafts.glsl upsampled_gathered_estimate_at).
layout(constant_id = 4) const bool kRatio = false;

layout(push_constant) uniform Params {
    uint eye_base;
    float far_m;
    float same_fraction;  // render/passes/block_sum_pass.hpp kBlockSumSameSurface
    uint pad;
    uvec2 render_extent;
    uvec2 extent;         // the rendered part of these images
} params;
layout(set = 0, binding = 1) uniform sampler2DArray source;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(location = 0) out vec4 out_sum;

float texel_depth(ivec2 texel, uint eye) {
    ivec2 pixel = fraction_pixel(texel, kDivisor, ivec2(params.render_extent) - 1);
    return linear_depth(eye, texelFetch(depth, ivec3(pixel, eye), 0).r, params.far_m);
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    int axis = kAxisY ? 1 : 0;
    int span = int(params.extent[axis]);
    int start = clamp(texel[axis] - (kBlock - 1) / 2, 0, max(span - kBlock, 0));
    int end = min(start + kBlock, span);
    float centre_depth = kDepthInZ ? texelFetch(source, ivec3(texel, eye), 0).z : texel_depth(texel, eye);
    vec4 sum = vec4(0.0);
    for (int i = start; i < end; ++i) {
        ivec2 at = texel;
        at[axis] = i;
        vec4 value = texelFetch(source, ivec3(at, eye), 0);
        float depth_at = kDepthInZ ? value.z : texel_depth(at, eye);
        if (i == texel[axis] || same_surface(depth_at, centre_depth, params.same_fraction)) sum += value;
    }
    if (kDepthInZ) sum.z = centre_depth;
    if (kRatio && kAxisY) sum.xy = vec2(ratio_of(sum.xy), 1.0);
    out_sum = sum;
}
