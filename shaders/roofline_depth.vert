#version 460
#extension GL_EXT_multiview : require
// The roofline's triangle probe (render/roofline.cpp): the frame's visible triangles,
// already in world space, depth only (no fragment shader), both eyes by multiview.
layout(push_constant) uniform Eyes {
    mat4 view_projection[2];
} eyes;

layout(location = 0) in vec3 in_position;

void main() { gl_Position = eyes.view_projection[gl_ViewIndex] * vec4(in_position, 1.0); }
