#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance at ½ or ¼ size, upsampled depth-aware to the render size
// (render/passes/ao_pass.hpp; shafts.glsl upsampled_packed_estimate_at: one gather of the
// packed (A, representative view depth) texels) into the (A, 1) image the forward pass
// reads, so no obscurance leaks across a silhouette.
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
layout(set = 0, binding = 1) uniform usampler2DArray estimate;  // packed
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(location = 0) out vec2 out_accessibility;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    float pixel_depth = min(linear_depth(eye, texelFetch(depth, ivec3(pixel, eye), 0).r, params.far_m), kPackedFarM);
    float a = upsampled_packed_estimate_at(estimate, 1.0 / vec2(textureSize(estimate, 0).xy), vec2(pixel) + 0.5,
                                           pixel_depth, eye, kDivisor, ivec2(params.extent), params.same_fraction);
    out_accessibility = vec2(a, 1.0);
}
