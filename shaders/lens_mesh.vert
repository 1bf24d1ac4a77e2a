#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// The lens mesh (render/lens_mesh.hpp): each vertex carries, per colour channel, the
// direction in the display pose that the lens model samples there. Timewarp rotates those
// directions into the render pose here, per vertex; a rotation is linear, so the
// interpolated rotated direction is the rotation of the interpolated one and the fragment
// stage's divide stays exact. The per-eye constants go to the fragment stage as flat
// varyings (a uniform read per fragment is costly on lavapipe, distortion.vert).
#include "frame.glsl"

// Mirrors LensMeshPush (render/passes/lens_mesh_pass.cpp); the inset's part is read only
// when foveated (lens_mesh.frag's kRegion above 0).
layout(push_constant) uniform Draw {
    uint eye_base;
    float blend;
    uint pad0, pad1;
    vec4 inset_map[2];  // per eye: inset uv = field uv · xy + zw
} draw;
layout(location = 0) in vec2 in_panel;    // panel uv, (0, 0) top-left
layout(location = 1) in vec2 in_tangent;  // the panel point's tangent position
layout(location = 2) in vec3 in_depth;    // per channel: the direction's z
layout(location = 3) in float in_eye;
layout(location = 0) noperspective out vec3 out_dir_r;  // per channel: (eye-image texel uv · w, w)
layout(location = 1) noperspective out vec3 out_dir_g;
layout(location = 2) noperspective out vec3 out_dir_b;
layout(location = 3) flat out vec3 out_scale_layer;  // xy render scale, z layer
layout(location = 4) flat out vec4 out_inset_map;   // inset uv = scaled uv · xy + zw
layout(location = 5) flat out float out_blend;

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    mat3 warp = mat3(frame.timewarp[eye]);
    // The render's uv of s as distortion.frag's source_uv has it, s·a + b, then scaled into
    // the rendered part of the eye image. Both are affine in s = d.xy / w (w = -d.z), so
    // (uv·w, w) is linear in the direction d: interpolated without perspective and divided
    // per fragment it gives the exact uv, and the fragment stage does one divide per channel.
    vec4 tf = frame.eyes[eye].tan_fov;
    vec2 a = vec2(1.0 / (tf.y - tf.x), -1.0 / (tf.z - tf.w));
    vec2 b = vec2(-tf.x * a.x, -tf.z * a.y);
    vec2 scale = frame.render_scale.xy;
    vec3 planar = warp * vec3(in_tangent, 0.0);
    vec3 d_r = planar + warp[2] * in_depth.r;
    vec3 d_g = planar + warp[2] * in_depth.g;
    vec3 d_b = planar + warp[2] * in_depth.b;
    out_dir_r = vec3((d_r.xy * a - d_r.z * b) * scale, -d_r.z);
    out_dir_g = vec3((d_g.xy * a - d_g.z * b) * scale, -d_g.z);
    out_dir_b = vec3((d_b.xy * a - d_b.z * b) * scale, -d_b.z);
    out_scale_layer = vec3(scale, float(eye));
    vec4 inset = draw.inset_map[eye];
    out_inset_map = vec4(inset.xy / scale, inset.zw);
    out_blend = draw.blend;
    // Multiview draws both eyes' triangles in each view: the other eye's collapse to a point.
    bool own = uint(in_eye) == eye;
    gl_Position = own ? vec4(in_panel * 2.0 - 1.0, 0.0, 1.0) : vec4(-2.0, -2.0, 0.0, 1.0);
}
