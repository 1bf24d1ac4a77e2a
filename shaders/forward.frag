#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_multiview : require
// The forward pass's surfaces: textures, then the material's shading model (shading.glsl,
// docs/rendering.md "Shading models") evaluated here per pixel, or — in the variant
// SHADED_PER_VERTEX (draw.glsl) — taken from the vertex shader's interpolated result (Gouraud), with the
// per-pixel base colour still modulating its diffuse part.
#include "frame.glsl"
#include "draw.glsl"
#include "material.glsl"
#define FLAT_LIGHTS_IN
#include "shading.glsl"
#include "forward_output.glsl"

layout(location = 0) in vec3 in_world;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(location = 4) in vec3 in_to_eye;
layout(location = 5) in vec3 in_vertex_diffuse;   // per-vertex draws only
layout(location = 6) in vec3 in_vertex_specular;

layout(location = 0) out vec4 out_color;

// Ambient obscurance (render/passes/ao_pass.hpp, docs/rendering.md "Ambient obscurance"):
// the accessibility A of this pixel's surface, (A, weight) at the render size; only the
// ambient (image-based) term is multiplied by it. AO_INDIRECT 1: the digest's cheap
// indirect I ≈ L_r·(1 − A) solved with L_r = a(E·A + I): L_r = a·E·A / (1 − a(1 − A)), the
// sum of all bounces between surfaces of this albedo; per channel, the denominator kept
// above 1e-3 (a white surface fully enclosed would otherwise divide 0 by 0). AO_INDIRECT 2:
// colour bleeding, the occluders' previous-frame colour I (ao_bleeding, summed over the
// same texels as A, so A's weight divides it), and for the disoccluded share of the
// occluded samples (no history there) the cheap indirect in proportion.
layout(constant_id = 8) const bool SCENE_HAS_AO = false;
layout(constant_id = 9) const uint AO_INDIRECT = 0u;  // 0 none, 1 cheap, 2 bleeding
layout(set = 0, binding = 8) uniform sampler2DArray ambient_accessibility;
layout(set = 0, binding = 9) uniform sampler2DArray ambient_bleeding;

ivec3 ao_texel() { return ivec3(ivec2(gl_FragCoord.xy), gl_ViewIndex + draw.eye_base); }

// (A, the block sum's weight)
vec2 accessibility() {
    if (!SCENE_HAS_AO) return vec2(1.0);
    vec2 v = texelFetch(ambient_accessibility, ao_texel(), 0).xy;
    float a = v.y > 0.0 ? v.x / v.y : 1.0;
    return vec2(isnan(a) ? 1.0 : clamp(a, 0.0, 1.0), max(v.y, 1e-6));
}

vec3 cheap_indirect_gain(vec3 albedo, float a) {
    vec3 bounce = clamp(albedo, 0.0, 1.0) * (1.0 - a);
    return a * bounce / max(1.0 - bounce, vec3(1e-3));
}

vec4 fetch_at(int index, sampler2D tex, vec2 uv, vec4 fallback) {
    return index < 0 ? fallback : texture(tex, uv);
}
vec4 fetch(int index, sampler2D tex, vec4 fallback) { return fetch_at(index, tex, in_uv, fallback); }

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

// Specular anti-aliasing after Tokuyoshi and Kaplanyan ("Improved Geometric Specular
// Antialiasing", 2019), with Filament's constants: the screen-space variance of the shading
// normal over the pixel footprint, σ² = k (|∂n/∂x|² + |∂n/∂y|²), widens the GGX α² by
// min(2σ², κ). A highlight narrower than a pixel then spreads over the pixels it touches
// instead of sparkling as it falls on and off pixel centres; flat, smooth surfaces keep
// their roughness (zero variance). `perceptual` is the material's roughness r (α = r²).
const float kSpecularAaVariance = 0.15;  // k: the filter kernel's variance, in pixels²
const float kSpecularAaThreshold = 0.2;  // κ: the most α² may grow by
float specular_aa_roughness(float perceptual, vec3 n) {
    vec3 du = dFdx(n), dv = dFdy(n);
    float variance = kSpecularAaVariance * (dot(du, du) + dot(dv, dv));
    float a = perceptual * perceptual;
    float a2 = clamp(a * a + min(2.0 * variance, kSpecularAaThreshold), 0.0, 1.0);
    return sqrt(sqrt(a2));
}

// ABLATE_MATERIAL's stand-in: a grey rough dielectric without textures.
const Material kConstantMaterial = Material(vec4(0.6, 0.6, 0.6, 1.0), vec4(0.0, 0.0, 0.0, 0.5), vec4(0.0, 0.8, 1.0, 1.0),
                                            ivec4(-1), ivec4(-1, 0, 0, 0), vec4(0.0), vec4(0.0));

void main() {
    // An if, not ?: (glslang's select of the table's and the constant's struct types is invalid SPIR-V).
    Material m = kConstantMaterial;
    if (!ablated(ABLATE_MATERIAL)) {
        m = draw_material;
        m.textures0 = ivec4(material_has_texture(0u) ? m.textures0.x : -1, material_has_texture(1u) ? m.textures0.y : -1,
                            material_has_texture(2u) ? m.textures0.z : -1, material_has_texture(3u) ? m.textures0.w : -1);
        if (!material_has_texture(4u)) m.textures1.x = -1;
        if (MATERIAL_MODEL != kFromTable) {
            m.model.x = float(MATERIAL_MODEL);
            m.textures1.z = SPECULAR_AA ? 1 : 0;  // the variant's specular AA: the scene's and the material's
        }
        if (MATERIAL_ALPHA_MODE != kFromTable) m.textures1.y = int(MATERIAL_ALPHA_MODE);
    }
    vec4 base = m.base_color * fetch(m.textures0.x, base_color_texture, vec4(1.0));
    int alpha_mode = m.textures1.y;
    // Alpha to coverage keeps the glTF cutoff: coverage is ½ where alpha crosses it and
    // goes from none to full over one pixel's change of alpha (a sharpened, not a raw,
    // alpha: raw alpha would let a 0.3-alpha texel cover a third of the pixel). The change
    // per pixel is fetched one pixel over in x and in y, not fwidth(alpha): on lavapipe the
    // derivative of a fetched value is wrong along a triangle's edges (its helper pixels),
    // which drew seams of partial coverage along every inner edge of a masked mesh.
    float coverage = 1.0;
    if (SCENE_HAS_ALPHA_MASK && ALPHA_TO_COVERAGE) {
        if (alpha_mode == 1) {
            vec2 dx = dFdx(in_uv), dy = dFdy(in_uv);
            float ax = m.base_color.a * fetch_at(m.textures0.x, base_color_texture, in_uv + dx, vec4(1.0)).a;
            float ay = m.base_color.a * fetch_at(m.textures0.x, base_color_texture, in_uv + dy, vec4(1.0)).a;
            float alpha_width = max(abs(ax - base.a) + abs(ay - base.a), 1e-4);
            coverage = clamp((base.a - m.emissive_alpha_cutoff.a) / alpha_width + 0.5, 0.0, 1.0);
        }
    } else if ((SCENE_HAS_ALPHA_MASK || ablated(UNDO_NO_DISCARD)) && alpha_mode == 1 && base.a < m.emissive_alpha_cutoff.a) {
        discard;
    }
    if (ablated(ABLATE_SHADING)) {
        out_color = forward_output(base.rgb, coverage);
        return;
    }

    vec2 roughness_metallic = fetch(m.textures0.y, metallic_roughness_texture, vec4(1.0)).gb;
    Surface s = material_surface(m, base.rgb, roughness_metallic);
    float occlusion = mix(1.0, fetch(m.textures0.w, occlusion_texture, vec4(1.0)).r, m.params.w);
    Reflected lit;
    if (SHADED_PER_VERTEX) {
        lit = Reflected(in_vertex_diffuse * occlusion, in_vertex_specular * occlusion);
    } else {
        vec3 v = normalize(in_to_eye);
        vec3 n = shading_normal(m, gl_FrontFacing);
        // GGX models only (metallic-roughness, PBS); the material switch is uniform per draw.
        if (SPECULAR_AA && m.textures1.z != 0 && s.model <= MODEL_PBS) s.roughness = specular_aa_roughness(s.roughness, n);
        vec2 ao = accessibility();
        float a = ao.x;
        lit = shade(s, in_world, n, v, occlusion * a);
        if (SCENE_HAS_AO && AO_INDIRECT != 0u && !ablated(ABLATE_IBL)) {
            vec3 cheap = environment_reflected(s, n, v).diffuse * occlusion * cheap_indirect_gain(surface_diffuse_color(s), a);
            if (AO_INDIRECT == 1u) {
                lit.diffuse += cheap;
            } else {
                vec4 b = max(texelFetch(ambient_bleeding, ao_texel(), 0) / ao.y, vec4(0.0));
                lit.diffuse += occlusion * b.rgb + cheap * clamp(b.a / max(1.0 - a, 1e-3), 0.0, 1.0);
            }
        }
    }
    vec3 emissive = m.emissive_alpha_cutoff.rgb * fetch(m.textures1.x, emissive_texture, vec4(1.0)).rgb;
    vec3 color = surface_diffuse_color(s) * lit.diffuse + lit.specular + emissive;
    out_color = forward_output(color, alpha_mode == 2 ? base.a : coverage);
}
