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

layout(location = 0) in vec3 in_world;
layout(location = 1) in vec3 in_normal;
layout(location = 2) in vec4 in_tangent;
layout(location = 3) in vec2 in_uv;
layout(location = 4) in vec3 in_to_eye;

layout(location = 0) out vec4 out_color;

layout(set = 0, binding = 2) uniform samplerCube irradiance_map;   // E/π
layout(set = 0, binding = 3) uniform samplerCube prefiltered_map;  // GGX, mip = roughness × (levels − 1)
layout(set = 0, binding = 4) uniform sampler2D brdf_lut;           // (n·v, roughness) → (A, B)
layout(set = 0, binding = 5) uniform sampler2DArray shadow_map;    // one depth layer per cascade

struct Material {
    vec4 base_color;
    vec4 emissive_alpha_cutoff;   // rgb emissive, a alpha cutoff
    vec4 params;                  // x metallic, y roughness, z normal scale, w occlusion strength
    ivec4 textures0;              // base colour, metallic-roughness, normal, occlusion
    ivec4 textures1;              // x emissive, y alpha mode (0 opaque, 1 mask, 2 blend)
};

// One descriptor set per material: its factors and its five textures (a 1×1 white
// stand-in where the material has none; the index < 0 says to ignore it).
layout(set = 1, binding = 0, std430) readonly buffer Materials { Material materials[]; };
layout(set = 1, binding = 1) uniform sampler2D base_color_texture;
layout(set = 1, binding = 2) uniform sampler2D metallic_roughness_texture;
layout(set = 1, binding = 3) uniform sampler2D normal_texture;
layout(set = 1, binding = 4) uniform sampler2D occlusion_texture;
layout(set = 1, binding = 5) uniform sampler2D emissive_texture;

vec4 fetch(int index, sampler2D tex, vec4 fallback) {
    return index < 0 ? fallback : texture(tex, in_uv);
}

float distribution_ggx(float n_dot_h, float a2) {
    float d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (PI * d * d);
}

float visibility_smith(float n_dot_v, float n_dot_l, float a2) {
    float gv = n_dot_l * sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    float gl = n_dot_v * sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / max(gv + gl, 1e-6);
}

// Environment light reflected toward v. Split sum (Karis 2013): specular = pre-filtered
// radiance × (F0·A + B). Single-scattering GGX loses energy at high roughness (A + B < 1),
// so the lost part comes back as multiply scattered light (Fdez-Agüera 2019, "A
// Multiple-Scattering Microfacet Model for Real-Time Image-based Lighting"), lit by the
// irradiance; the diffuse lobe gets what neither specular term took. A white surface in a
// uniform environment of radiance L therefore reflects exactly L (the white furnace).
vec3 environment_light(vec3 n, vec3 v, float n_dot_v, float roughness, vec3 f0, vec3 diffuse_color) {
    if (uint(frame.background.w + 0.5) == 0u) return vec3(0.0);  // no environment: no IBL
    // Explicit lod 0 on the single-level images: no derivatives or lod selection per fetch
    // (measurably cheaper on lavapipe, the same result).
    vec2 ab = textureLod(brdf_lut, vec2(n_dot_v, roughness), 0.0).rg;
    vec3 r = reflect(-v, n);
    float lod = roughness * float(textureQueryLevels(prefiltered_map) - 1);
    vec3 radiance = textureLod(prefiltered_map, r, lod).rgb;
    vec3 irradiance = textureLod(irradiance_map, n, 0.0).rgb;
    vec3 single = f0 * ab.x + ab.y;
    float lost = 1.0 - (ab.x + ab.y);
    vec3 f_average = f0 + (1.0 - f0) / 21.0;
    vec3 multiple = lost * single * f_average / max(1.0 - f_average * lost, vec3(1e-4));
    vec3 diffuse = diffuse_color * (1.0 - single - multiple);
    return single * radiance + (multiple + diffuse) * irradiance;
}

vec3 light_incidence(Light light, vec3 p, out vec3 l) {
    uint type = uint(light.position_type.w + 0.5);
    vec3 radiance = light.color_intensity.rgb * light.color_intensity.w;
    if (type == 0u) {
        l = -normalize(light.direction_range.xyz);
        return radiance;
    }
    vec3 to_light = light.position_type.xyz - p;
    float d2 = max(dot(to_light, to_light), 1e-8);
    l = to_light * inversesqrt(d2);
    float attenuation = 1.0 / d2;
    float range = light.direction_range.w;
    if (range > 0.0) {  // KHR_lights_punctual recommended window
        float r = sqrt(d2) / range;
        attenuation *= clamp(1.0 - r * r * r * r, 0.0, 1.0);
    }
    if (type == 2u) {
        float cos_angle = dot(normalize(light.direction_range.xyz), -l);
        float t = clamp((cos_angle - light.cone.x) * light.cone.y, 0.0, 1.0);
        attenuation *= t * t;
    }
    return radiance * attenuation;
}

// Fraction of the shadowed light reaching p through cascade c: normal offset and a
// slope-scaled depth bias (both in texels of the cascade) against acne, then a square PCF
// kernel of nearest taps compared by hand (docs/rendering.md, "Shadows").
float cascade_visibility(int c, int set, vec3 p, vec3 n, vec3 l) {
    int layer = set * int(frame.shadows.params.x + 0.5) + c;
    float texel = frame.shadows.texel[set][c];
    float n_dot_l = clamp(dot(n, l), 0.0, 1.0);
    float sin_theta = sqrt(1.0 - n_dot_l * n_dot_l);
    vec3 offset_p = p + n * (frame.shadows.filtering.y * texel * sin_theta);
    vec4 clip = frame.shadows.cascades[layer] * vec4(offset_p, 1.0);
    vec3 ndc = clip.xyz / clip.w;
    vec2 uv = ndc.xy * 0.5 + 0.5;
    if (any(lessThan(uv, vec2(0.0))) || any(greaterThan(uv, vec2(1.0))) || ndc.z > 1.0) return 1.0;
    float tan_theta = min(sin_theta / max(n_dot_l, 1e-3), 4.0);
    float bias = frame.shadows.filtering.x * texel * (1.0 + tan_theta) * frame.shadows.depth_per_metre[set][c];
    int radius = int(frame.shadows.filtering.z + 0.5);
    vec2 step = vec2(1.0 / frame.shadows.filtering.w);
    float lit = 0.0;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            float stored = textureLod(shadow_map, vec3(uv + vec2(dx, dy) * step, float(layer)), 0.0).r;
            lit += ndc.z - bias <= stored ? 1.0 : 0.0;
        }
    float taps = float((2 * radius + 1) * (2 * radius + 1));
    return lit / taps;
}

// The cascade is picked by view depth along the head's forward axis, which both eyes share
// (their views differ by a sideways offset only), so a point gets the same cascade — and
// the same shadow — in both eyes. Across the last `band` of a cascade's range the result
// blends into the next cascade (the last one fades to unshadowed).
float shadow_visibility(vec3 p, vec3 n, vec3 l) {
    int count = int(frame.shadows.params.x + 0.5);
    int set = frame.shadows.sets.x > 1.5 ? int(gl_ViewIndex + draw.eye_base) : 0;
    float depth = -(frame.eyes[0].view * vec4(p, 1.0)).z;
    for (int c = 0; c < count; ++c) {
        float far_c = frame.shadows.split_far[c];
        if (depth > far_c) continue;
        float near_c = c == 0 ? 0.0 : frame.shadows.split_far[c - 1];
        float band = frame.shadows.params.w * (far_c - near_c);
        float v = cascade_visibility(c, set, p, n, l);
        float t = band > 0.0 ? clamp((depth - (far_c - band)) / band, 0.0, 1.0) : 0.0;
        if (t > 0.0) v = mix(v, c + 1 < count ? cascade_visibility(c + 1, set, p, n, l) : 1.0, t);
        return v;
    }
    return 1.0;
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
        if (frame.shadows.params.x > 0.5 && i == uint(frame.shadows.params.y + 0.5)) {
            // Strength 1 removes the light fully; below 1 only darkens (algorithms digest 2.2).
            incident *= mix(1.0, shadow_visibility(in_world, n, l), frame.shadows.params.z);
        }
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
