#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// The interleaved-sampling block sum (section 4.5 of the algorithms digest;
// render/passes/block_sum_pass.hpp), one axis per pass (separable: 2M taps, not M²).
// Input texels hold (x: an estimate times its weight, y: the weight): ambient obscurance's
// at full size (packed texels — the light shafts', ambient obscurance's below full size —
// have their own, packed_sum_x.frag and packed_sum_y.frag); the output holds the same sums
// over a window of M texels along the axis. All four channels are summed alike (an RGBA
// image — ambient obscurance's colour bleeding — gets the same texels as the (value,
// weight) image of the same effect, so that one's weight divides both; an RG image drops z
// and w). The window is the M texels around this one inside the rendered part (shafts.glsl
// block_window); after both axes every texel has each of the M² interleaved sample sets
// once, and Σ x / Σ y is the estimate over all of them. A texel whose representative depth
// differs from the centre's (another surface: a silhouette) is left out, value and weight
// together, so the division averages over this surface's texels only; the centre itself
// always counts.
#include "frame.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const int kBlock = 4;     // M
layout(constant_id = 1) const bool kAxisY = false;
layout(constant_id = 2) const int kDivisor = 1;   // the images are 1/kDivisor of the render size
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
    ivec2 window = block_window(texel[axis], int(params.extent[axis]), kBlock);
    float centre_depth = texel_depth(texel, eye);
    vec4 sum = vec4(0.0);
    for (int i = window.x; i < window.y; ++i) {
        ivec2 at = texel;
        at[axis] = i;
        vec4 value = texelFetch(source, ivec3(at, eye), 0);
        if (i == texel[axis] || same_surface(texel_depth(at, eye), centre_depth, params.same_fraction)) sum += value;
    }
    out_sum = sum;
}
