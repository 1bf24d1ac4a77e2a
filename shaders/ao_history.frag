#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance's colour bleeding, the history (render/passes/ao_pass.hpp): this
// frame's forward colour and view depth, which the next frame's ao_bleeding.frag reads
// where its samples are occluded (reprojected, checked against the depth kept here).
#include "frame.glsl"
#include "tonemap.glsl"
#include "shafts.glsl"

layout(push_constant) uniform Params {
    uint eye_base;
    float far_m;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray hdr_color;
layout(set = 0, binding = 2) uniform sampler2DArray depth;
layout(location = 0) out vec4 out_history;  // (rgb, view depth; 0: the sky, never an occluder)

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec3 at = ivec3(ivec2(gl_FragCoord.xy), eye);
    float view_depth = linear_depth(eye, texelFetch(depth, at, 0).r, params.far_m);
    vec3 colour = sanitize_radiance(texelFetch(hdr_color, at, 0).rgb);
    out_history = vec4(colour, view_depth < params.far_m ? min(view_depth, 65504.0) : 0.0);
}
