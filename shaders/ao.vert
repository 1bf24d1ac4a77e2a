#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Ambient obscurance's quad (shaders/fullscreen.vert's two triangles), plus, flat, what the
// estimate (ao.glsl) would otherwise compute from the frame uniforms for each of the five
// depths it reconstructs per texel: the vector from the eye to a render pixel's point on
// the near plane is affine in the pixel (the inverse view-projection's w is the same for
// every point of the near plane; shafts_apply.vert says the same), so it is
// to_near_origin + (p.x + ½)·to_near_per_x + (p.y + ½)·to_near_per_y, three multiply-adds
// where view_ray_at takes a matrix product and a division.
#include "frame.glsl"

// Mirrors ao.glsl's Params.
layout(push_constant) uniform Params {
    uint eye_base;
    float radius;
    float alpha;
    float inv_alpha;
    float bias_radius;
    float bias_depth;
    float far_m;
    uint pad;
    uvec2 render_extent;
} params;

layout(location = 0) in vec2 in_corner;
layout(location = 0) flat out vec3 out_to_near_origin;  // eye → the near-plane point of pixel corner (0, 0)
layout(location = 1) flat out vec3 out_to_near_per_x;   // … its change per render pixel in x
layout(location = 2) flat out vec3 out_to_near_per_y;   // … and in y
layout(location = 3) flat out vec3 out_eye_position;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    gl_Position = vec4(in_corner * 2.0 - 1.0, 0.0, 1.0);
    vec2 extent = vec2(params.render_extent);
    vec3 origin = eye_to_near_plane(eye, vec2(-1.0));
    out_to_near_origin = origin;
    out_to_near_per_x = (eye_to_near_plane(eye, vec2(1.0, -1.0)) - origin) / extent.x;
    out_to_near_per_y = (eye_to_near_plane(eye, vec2(-1.0, 1.0)) - origin) / extent.y;
    out_eye_position = frame.eyes[eye].position.xyz;
}
