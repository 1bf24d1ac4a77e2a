#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// The forward pass's surfaces: textures, then the material's shading model (shading.glsl,
// docs/rendering.md "Shading models") evaluated here per pixel, or — for a draw flagged
// DRAW_PER_VERTEX — taken from the vertex shader's interpolated result (Gouraud), with the
// per-pixel base colour still modulating its diffuse part.
#include "frame.glsl"
#include "draw.glsl"
#include "material.glsl"
#include "shading.glsl"

layout(location = 0) in vec3 in_world;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(location = 4) in vec3 in_to_eye;
layout(location = 5) in vec3 in_vertex_diffuse;   // per-vertex draws only
layout(location = 6) in vec3 in_vertex_specular;

layout(location = 0) out vec4 out_color;

vec4 fetch(int index, sampler2D tex, vec4 fallback) {
    return index < 0 ? fallback : texture(tex, in_uv);
}

vec3 shading_normal(Material m, bool front) {
    vec3 n = normalize(in_normal);
    if (!front) n = -n;
    if (m.textures0.z < 0) return n;
    vec3 t = in_tangent.xyz - n * dot(n, in_tangent.xyz);
    if (dot(t, t) < 1e-12) return n;
    t = normalize(t);
    vec3 b = cross(n, t) * (in_tangent.w < 0.0 ? -1.0 : 1.0);
    vec3 tn = texture(normal_texture, in_uv).xyz * 2.0 - 1.0;
    tn.xy *= m.params.z;
    return normalize(mat3(t, b, n) * tn);
}

// ABLATE_MATERIAL's stand-in: a grey rough dielectric without textures.
const Material kConstantMaterial = Material(vec4(0.6, 0.6, 0.6, 1.0), vec4(0.0, 0.0, 0.0, 0.5), vec4(0.0, 0.8, 1.0, 1.0),
                                            ivec4(-1), ivec4(-1, 0, 0, 0), vec4(0.0), vec4(0.0));

void main() {
    // An if, not ?: (glslang's select of the table's and the constant's struct types is invalid SPIR-V).
    Material m = kConstantMaterial;
    if (!ablated(ABLATE_MATERIAL)) m = materials[draw.material];
    vec4 base = m.base_color * fetch(m.textures0.x, base_color_texture, vec4(1.0));
    int alpha_mode = m.textures1.y;
    if ((SCENE_HAS_ALPHA_MASK || ablated(UNDO_NO_DISCARD)) && alpha_mode == 1 && base.a < m.emissive_alpha_cutoff.a) discard;
    if (ablated(ABLATE_SHADING)) {
        out_color = vec4(base.rgb, 1.0);
        return;
    }

    vec2 roughness_metallic = fetch(m.textures0.y, metallic_roughness_texture, vec4(1.0)).gb;
    Surface s = material_surface(m, base.rgb, roughness_metallic);
    float occlusion = mix(1.0, fetch(m.textures0.w, occlusion_texture, vec4(1.0)).r, m.params.w);
    Reflected lit;
    if ((draw.flags & DRAW_PER_VERTEX) != 0u) {
        lit = Reflected(in_vertex_diffuse * occlusion, in_vertex_specular * occlusion);
    } else {
        vec3 v = normalize(in_to_eye);
        lit = shade(s, in_world, shading_normal(m, gl_FrontFacing), v, occlusion);
    }
    vec3 emissive = m.emissive_alpha_cutoff.rgb * fetch(m.textures1.x, emissive_texture, vec4(1.0)).rgb;
    vec3 color = surface_diffuse_color(s) * lit.diffuse + lit.specular + emissive;
    // The HDR target is half float: a 10^6-lux light on a tight lobe exceeds 65504, which a
    // driver may store as Inf. Clamp there (and drop NaN) so no frame ever holds either.
    color = mix(min(color, vec3(65504.0)), vec3(0.0), isnan(color));
    out_color = vec4(color, alpha_mode == 2 ? base.a : 1.0);
}
