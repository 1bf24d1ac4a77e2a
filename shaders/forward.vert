#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// Transforms a vertex for its eye; shaded per vertex (SHADED_PER_VERTEX) it also lights it (Gouraud):
// the material's factors (no textures: they are applied per pixel) and the vertex normal,
// turned toward the eye, feed the same shading as the per-pixel path (shading.glsl).
#include "frame.glsl"
#include "draw.glsl"
#include "material.glsl"
#define FLAT_LIGHTS_OUT
#include "shading.glsl"

layout(location = 0) in vec3 in_position;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;

layout(location = 0) out vec3 out_world;
layout(location = 1) out vec3 out_normal;
layout(location = 2) out vec4 out_tangent;
layout(location = 3) out vec2 out_uv;
layout(location = 4) out vec3 out_to_eye;  // affine in position: interpolates exactly
layout(location = 5) out vec3 out_vertex_diffuse;   // per-vertex variant only
layout(location = 6) out vec3 out_vertex_specular;

void light_vertex(vec3 p, vec3 n, vec3 to_eye) {
    Material m = draw_material;
    vec3 v = normalize(to_eye);
    n = normalize(n);
    // A double-sided surface is lit on the side the eye sees (per vertex: a guess near the
    // silhouette, where the fragment stage would know from gl_FrontFacing).
    if ((draw.flags & DRAW_DOUBLE_SIDED) != 0u && dot(n, v) < 0.0) n = -n;
    Reflected lit = shade(material_surface(m, m.base_color.rgb, vec2(1.0)), p, n, v, 1.0);
    out_vertex_diffuse = lit.diffuse;
    out_vertex_specular = lit.specular;
}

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
    if (SHADED_PER_VERTEX) light_vertex(out_world, out_normal, out_to_eye);
    else write_flat_lights();
    gl_Position = frame.eyes[eye].view_projection * world;
}
