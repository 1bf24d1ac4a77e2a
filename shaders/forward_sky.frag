#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// The background where no geometry was drawn: drawn after opaque geometry at depth 0
// (infinitely far in reverse-Z) with a >= test, so covered pixels are never shaded.
#include "frame.glsl"
#include "draw.glsl"
#include "environment.glsl"
#include "forward_output.glsl"

layout(set = 0, binding = 1) uniform sampler2D environment_map;
layout(location = 0) in vec2 in_uv;
layout(location = 0) out vec4 out_color;

void main() {
    uint eye = gl_ViewIndex + draw.eye_base;
    vec4 tf = frame.eyes[eye].tan_fov;
    // uv spans the rendered sub-rectangle: straight to the tangent-space direction.
    vec3 d_eye = normalize(vec3(mix(tf.x, tf.y, in_uv.x), mix(tf.z, tf.w, in_uv.y), -1.0));
    vec3 d = normalize(transpose(mat3(frame.eyes[eye].view)) * d_eye);
    // Clamped as forward.frag clamps the geometry (forward_output.glsl).
    out_color = forward_output(environment_radiance(d, environment_map), 1.0);
}
