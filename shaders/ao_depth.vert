#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance's depth prepass (render/passes/ao_depth_pass.hpp): the opaque draws
// through each eye's view-projection, as forward.vert places them.
#include "frame.glsl"

layout(push_constant) uniform AoDepthDraw {
    mat4 model;
    uint eye_base;
} draw;

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.eyes[gl_ViewIndex + draw.eye_base].view_projection * (draw.model * vec4(in_position, 1.0));
}
