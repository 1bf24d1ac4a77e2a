#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// Fullscreen quad for the distortion pass. The per-eye constants (fov tangents, the
// timewarp rotation) are read here, three times per view, and handed to the fragment
// stage as flat varyings: on lavapipe a dynamically indexed uniform read per fragment
// costs more than the whole rest of the pass.
#include "frame.glsl"

layout(push_constant) uniform Draw { uint eye_base; } draw;
layout(location = 0) in vec2 in_corner;  // render/passes/fullscreen_quad.hpp
layout(location = 0) out vec2 out_uv;
layout(location = 1) flat out vec4 out_tan_fov;
layout(location = 2) flat out vec3 out_warp0;
layout(location = 3) flat out vec3 out_warp1;
layout(location = 4) flat out vec3 out_warp2;
layout(location = 5) flat out float out_layer;

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec2 uv = in_corner;
    out_uv = uv;
    out_tan_fov = frame.eyes[eye].tan_fov;
    mat3 warp = mat3(frame.timewarp[eye]);
    out_warp0 = warp[0];
    out_warp1 = warp[1];
    out_warp2 = warp[2];
    out_layer = float(eye);
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
