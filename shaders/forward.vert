#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
#include "frame.glsl"
#include "draw.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;

layout(location = 0) out vec3 out_world;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec4 out_tangent;
layout(location = 3) out vec2 out_uv;
layout(location = 4) out vec3 out_to_eye;  // affine in position: interpolates exactly

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec4 world = draw.model * vec4(in_position, 1.0);
    mat3 normal_matrix = transpose(mat3(draw.normal_matrix[0].xyz, draw.normal_matrix[1].xyz,
                                        draw.normal_matrix[2].xyz));
    out_world = world.xyz;
    out_normal = normal_matrix * in_normal;
    out_tangent = vec4(mat3(draw.model) * in_tangent.xyz, in_tangent.w);
    out_uv = in_uv;
    out_to_eye = frame.eyes[eye].position.xyz - world.xyz;
    gl_Position = frame.eyes[eye].view_projection * world;
}
