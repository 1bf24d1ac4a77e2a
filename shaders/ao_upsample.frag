#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance at ½ or ¼ size, upsampled depth-aware to the render size
// (render/passes/ao_pass.hpp; shafts.glsl upsampled_estimate) into the (A, 1) image the
// forward pass reads, so no obscurance leaks across a silhouette.
#include "frame.glsl"
#include "shafts.glsl"

layout(constant_id = 0) const int kDivisor = 2;

layout(push_constant) uniform Params {
    uint eye_base;
    float far_m;
    float same_fraction;
    uint pad;
    uvec2 render_extent;
    uvec2 extent;  // the rendered part of the fractional estimate
} params;
layout(set = 0, binding = 1) uniform sampler2DArray estimate;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(location = 0) out vec2 out_accessibility;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float pixel_depth = linear_depth(eye, texelFetch(depth, ivec3(pixel, eye), 0).r, params.far_m);
    float a = upsampled_estimate(estimate, depth, pixel, pixel_depth, eye, kDivisor, ivec2(params.extent),
                                 ivec2(params.render_extent), params.far_m, params.same_fraction);
    out_accessibility = vec2(a, 1.0);
}
