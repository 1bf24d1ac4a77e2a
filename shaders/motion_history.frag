#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Motion blur's history for long exposures (render/passes/motion_history_pass.hpp): this
// frame's half-size output, which the next frame's motion_blur.frag averages with, and
// whether it carries a trail — differs visibly from the texel's own source colour (the
// render pixel 2h, or depth of field's texel h) — so the next frame keeps averaging it
// there even where the still world is all it sees. a: 1 kept, 2 kept with a trail (0, what
// a reset history reads: none).
#include "frame.glsl"
#include "tonemap.glsl"
#include "camera_blur.glsl"

layout(constant_id = 0) const bool kSourceHalf = false;  // the source is DoF's half-size image

layout(push_constant) uniform Params {
    uint eye_base;
    uint pad;
    uvec2 render_extent;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray blurred;  // hdr_motion
layout(set = 0, binding = 2) uniform sampler2DArray source;   // motion blur's input
layout(location = 0) out vec4 out_history;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 texel = ivec2(gl_FragCoord.xy);
    ivec2 at = kSourceHalf ? texel : camera_blur_pixel(texel, ivec2(params.render_extent) - 1);
    vec3 averaged = texelFetch(blurred, ivec3(texel, eye), 0).rgb;
    vec3 now = sanitize_radiance(texelFetch(source, ivec3(at, eye), 0).rgb);
    out_history = vec4(averaged, carries_trail(averaged, now) ? 2.0 : 1.0);
}
