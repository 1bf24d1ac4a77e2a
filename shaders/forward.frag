#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// glTF metallic-roughness shading of direct light (docs/rendering.md): GGX distribution,
// height-correlated Smith visibility, Schlick Fresnel, Lambert diffuse weighted by (1 - F),
// plus image-based lighting from the pre-convolved environment: the split sum (pre-filtered
// radiance × (F0·A + B)) with Fdez-Agüera's multiple-scattering energy compensation, and the
// irradiance cube on the diffuse lobe ("Image-based lighting" in docs/rendering.md).
#include "frame.glsl"
#include "draw.glsl"
#include "material.glsl"
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow_sampling.glsl"

layout(location = 0) in vec3 in_world;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(location = 4) in vec3 in_to_eye;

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

void main() {
    Material m = materials[draw.material];
    vec4 base = m.base_color * fetch(m.textures0.x, base_color_texture, vec4(1.0));
    int alpha_mode = m.textures1.y;
    if (alpha_mode == 1 && base.a < m.emissive_alpha_cutoff.a) discard;

    vec4 mr = fetch(m.textures0.y, metallic_roughness_texture, vec4(1.0));
    float metallic = clamp(m.params.x * mr.b, 0.0, 1.0);
    float roughness = clamp(m.params.y * mr.g, 0.03, 1.0);
    float occlusion = mix(1.0, fetch(m.textures0.w, occlusion_texture, vec4(1.0)).r, m.params.w);
    vec3 emissive = m.emissive_alpha_cutoff.rgb * fetch(m.textures1.x, emissive_texture, vec4(1.0)).rgb;

    vec3 v = normalize(in_to_eye);
    vec3 n = shading_normal(m, gl_FrontFacing);
    float n_dot_v = max(dot(n, v), 1e-4);
    vec3 f0 = mix(vec3(0.04), base.rgb, metallic);
    vec3 diffuse_color = base.rgb * (1.0 - metallic);
    float a2 = roughness * roughness * roughness * roughness;

    vec3 color = environment_light(n, v, n_dot_v, roughness, f0, diffuse_color) * occlusion;
    for (uint i = 0u; i < frame.counts.x; ++i) {
        vec3 l;
        vec3 incident = light_incidence(frame.lights[i], in_world, l);
        float n_dot_l = dot(n, l);
        if (n_dot_l <= 0.0) continue;
        incident *= light_shadow(i, in_world, n, l);  // the shadowed lights' visibility, strength applied
        vec3 h = normalize(l + v);
        float v_dot_h = max(dot(v, h), 0.0);
        vec3 f = f0 + (1.0 - f0) * pow(1.0 - v_dot_h, 5.0);
        vec3 specular = f * distribution_ggx(max(dot(n, h), 0.0), a2) * visibility_smith(n_dot_v, n_dot_l, a2);
        vec3 diffuse = (1.0 - f) * diffuse_color / PI;
        color += (diffuse + specular) * incident * n_dot_l;
    }
    color += emissive;
    out_color = vec4(color, alpha_mode == 2 ? base.a : 1.0);
}
