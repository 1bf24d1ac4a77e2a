#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Motion blur's object velocities (render/passes/velocity_pass.hpp): a moving instance's
// vertex through this frame's transform and view-projection, and through the previous
// frame's transform with the previous view-projection (head motion on) or this frame's
// (off: a head movement alone moves nothing).
#include "frame.glsl"

layout(constant_id = 0) const bool kHeadMotion = false;

layout(push_constant) uniform VelocityDraw {
    mat4 model;
    vec4 previous_rows[3];  // rows of the previous frame's (affine) model matrix
    uint eye_base;
} draw;

layout(location = 0) in vec3 in_position;
layout(location = 0) out vec4 out_current_clip;
layout(location = 1) out vec4 out_previous_clip;

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec4 p = vec4(in_position, 1.0);
    vec4 previous_world = vec4(dot(draw.previous_rows[0], p), dot(draw.previous_rows[1], p),
                               dot(draw.previous_rows[2], p), 1.0);
    mat4 previous_vp = kHeadMotion ? frame.previous_view_projection[eye] : frame.eyes[eye].view_projection;
    out_current_clip = frame.eyes[eye].view_projection * (draw.model * p);
    out_previous_clip = previous_vp * previous_world;
    gl_Position = out_current_clip;
}
