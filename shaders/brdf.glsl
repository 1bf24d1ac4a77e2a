// Reflectance models of the forward shaders (docs/rendering.md, "Shading models"), for
// analytic lights and for the pre-convolved environment. Each returns the light reflected
// toward the eye split in two, so that a per-vertex (Gouraud) evaluation can still apply
// per-pixel textures: colour = surface_diffuse_color(s) × diffuse + specular.
#include "environment_kind.glsl"

layout(set = 0, binding = 2) uniform samplerCube irradiance_map;   // E/π
layout(set = 0, binding = 3) uniform samplerCube prefiltered_map;  // GGX, mip = roughness × (levels − 1)
layout(set = 0, binding = 4) uniform sampler2D brdf_lut;           // (n·v, roughness) → (A, B)
layout(set = 0, binding = 7) uniform samplerCube phong_map;        // Phong, mip k = shininess 4^(5−k)

// The Phong chain's shininess per level: PHONG_TOP / 4^level (render/ibl/environment_lighting.hpp).
const float PHONG_TOP_SHININESS = 1024.0;

// What a model needs at one point, textures already applied.
struct Surface {
    uint model;        // MODEL_*
    vec3 albedo;       // base colour; Lambert k_d; the tint of mirror and refraction
    float metallic;    // metallic-roughness only
    float roughness;   // metallic-roughness; PBS 1 − smoothness (≥ 0.03 either way)
    vec3 specular;     // PBS reflectivity; Lambert + Phong k_s
    float shininess;   // Lambert + Phong
    float ior;         // refraction
};

struct Reflected {
    vec3 diffuse;   // multiplied by surface_diffuse_color()
    vec3 specular;  // added as it is
};

vec3 surface_diffuse_color(Surface s) {
    if (s.model == MODEL_METALLIC_ROUGHNESS) return s.albedo * (1.0 - s.metallic);
    if (s.model >= MODEL_MIRROR) return vec3(0.0);
    return s.albedo;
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

// Unpolarised Fresnel reflectance of a dielectric boundary, eta = n_inside / n_outside
// (exact, not Schlick: it is 0 at eta = 1 at every angle, so an ior-1 object vanishes).
float fresnel_dielectric(float cos_i, float eta) {
    float g2 = eta * eta - 1.0 + cos_i * cos_i;
    if (g2 < 0.0) return 1.0;  // total internal reflection
    float g = sqrt(g2);
    float a = (g - cos_i) / (g + cos_i);
    float b = (cos_i * (g + cos_i) - 1.0) / (cos_i * (g - cos_i) + 1.0);
    return 0.5 * a * a * (1.0 + b * b);
}

// The environment seen through a refracting object. One interface: the ray bends once on
// entry. Two interfaces (closed objects): the object is taken locally as the sphere
// tangent at the entry point; the exit normal is then n + 2 cos θt · t (independent of the
// sphere's radius), and the ray bends again on the way out.
vec3 refracted_direction(vec3 v, vec3 n, float ior, bool two_interfaces) {
    vec3 t = refract(-v, n, 1.0 / ior);
    if (!two_interfaces) return t;
    vec3 exit_normal = n + 2.0 * dot(t, -n) * t;
    vec3 out_dir = refract(t, -exit_normal, ior);
    return dot(out_dir, out_dir) > 0.0 ? out_dir : reflect(t, -exit_normal);
}

// The governor's environment-lighting knob (runtime/ibl_knob.hpp, IblLevel): 0 the split
// sum below; 1 its BRDF table fetch replaced by Karis' analytic fit of the table (2014,
// after Lazarov 2013); 2 also the pre-filtered map's trilinear fetch by the irradiance map
// at the reflected direction (the roughest lobe for every roughness). Each drops a fetch
// per pixel of every GGX material: the one part of IBL that costs per shaded pixel.
layout(constant_id = 10) const uint IBL_LEVEL = 0u;

// Karis' fit of the split sum's (scale, bias) of f0, for glossy and rough alike.
vec2 environment_brdf_fit(float n_dot_v, float roughness) {
    const vec4 c0 = vec4(-1.0, -0.0275, -0.572, 0.022);
    const vec4 c1 = vec4(1.0, 0.0425, 1.04, -0.04);
    vec4 r = roughness * c0 + c1;
    float a004 = min(r.x * r.x, exp2(-9.28 * n_dot_v)) * r.x + r.y;
    return vec2(-1.04, 1.04) * a004 + r.zw;
}

// Split-sum GGX reflection (Karis 2013) with Fdez-Agüera's multiple-scattering
// compensation (2019): single + multiple scattering of a Fresnel f0 surface.
// Returns the reflected environment light; `reflectance` is the directional albedo (single
// + multiple scattering) the diffuse term must leave out. `irradiance` is the caller's
// fetch at n, shared with its diffuse term.
vec3 ggx_environment(vec3 n, vec3 v, float roughness, vec3 f0, vec3 irradiance, out vec3 reflectance) {
    float n_dot_v = max(dot(n, v), 1e-4);
    vec2 ab = IBL_LEVEL == 0u ? textureLod(brdf_lut, vec2(n_dot_v, roughness), 0.0).rg
                              : environment_brdf_fit(n_dot_v, roughness);
    vec3 radiance;
    if (IBL_LEVEL >= 2u) {
        radiance = textureLod(irradiance_map, reflect(-v, n), 0.0).rgb;
    } else {
        float lod = roughness * float(textureQueryLevels(prefiltered_map) - 1);
        radiance = textureLod(prefiltered_map, reflect(-v, n), lod).rgb;
    }
    vec3 single = f0 * ab.x + ab.y;
    float lost = 1.0 - (ab.x + ab.y);
    vec3 f_average = f0 + (1.0 - f0) / 21.0;
    vec3 multiple = lost * single * f_average / max(1.0 - f_average * lost, vec3(1e-4));
    reflectance = single + multiple;
    return single * radiance + multiple * irradiance;
}

// The scene's materials use `model` (so the specialised shader holds its code) and s is one.
bool shaded_as(Surface s, uint model) { return scene_uses(model) && s.model == model; }

// The Phong pre-convolved chain: the two maps nearest the shininess, linearly interpolated
// by the trilinear fetch (weight linear in log shininess, the chain's spacing).
vec3 phong_environment(vec3 r, float shininess) {
    float levels = float(textureQueryLevels(phong_map));
    float lod = clamp(0.5 * (log2(PHONG_TOP_SHININESS) - log2(max(shininess, 1e-3))), 0.0, levels - 1.0);
    return textureLod(phong_map, r, lod).rgb;
}

// Environment light reflected toward v. A white surface in a uniform environment of
// radiance L reflects exactly L in every model but the glTF model's dielectric Fresnel
// (which is still energy-conserving): the white furnace of docs/rendering.md.
Reflected environment_reflected(Surface s, vec3 n, vec3 v) {
    Reflected o = Reflected(vec3(0.0), vec3(0.0));
    if (environment_kind() == 0u) return o;  // no environment: no IBL
    vec3 irradiance = textureLod(irradiance_map, n, 0.0).rgb;
    vec3 r = reflect(-v, n);
    if (shaded_as(s, MODEL_METALLIC_ROUGHNESS)) {
        vec3 reflectance;
        o.specular = ggx_environment(n, v, s.roughness, mix(vec3(0.04), s.albedo, s.metallic), irradiance, reflectance);
        o.diffuse = (1.0 - reflectance) * irradiance;
    } else if (shaded_as(s, MODEL_PBS)) {
        // Reflected at the surface (all of it: the reflectivity already chose the share) or
        // scattered diffusely: lerp, not a sum (algorithms digest 2.4).
        vec3 reflectance;
        o.specular = s.specular * ggx_environment(n, v, s.roughness, vec3(1.0), irradiance, reflectance);
        o.diffuse = (1.0 - s.specular) * irradiance;
    } else if (shaded_as(s, MODEL_LAMBERT_PHONG)) {
        o.diffuse = irradiance;
        o.specular = s.specular * phong_environment(r, s.shininess);
    } else if (shaded_as(s, MODEL_MIRROR)) {
        o.specular = s.albedo * textureLod(prefiltered_map, r, 0.0).rgb;
    } else if (scene_uses(MODEL_REFRACTION) || scene_uses(MODEL_REFRACTION_TWO_INTERFACES)) {
        float f = fresnel_dielectric(max(dot(n, v), 0.0), s.ior);
        vec3 t = refracted_direction(v, n, s.ior, s.model == MODEL_REFRACTION_TWO_INTERFACES);
        o.specular = f * textureLod(prefiltered_map, r, 0.0).rgb +
                     (1.0 - f) * s.albedo * textureLod(prefiltered_map, t, 0.0).rgb;
    }
    return o;
}

// Schlick's (1 − v·h)^5 by three multiplications: pow() is exp2(5·log2(x)) on lavapipe,
// two polynomial evaluations per pixel and light for an integer power.
float pow5(float x) {
    float x2 = x * x;
    return x2 * x2 * x;
}

// Light of radiance `incident` from direction l (n·l > 0) reflected toward v. Mirror and
// refraction reflect a punctual light only into a single direction: nothing to add.
Reflected direct_reflected(Surface s, vec3 n, vec3 v, vec3 l, vec3 incident) {
    Reflected o = Reflected(vec3(0.0), vec3(0.0));
    float n_dot_l = dot(n, l);
    float n_dot_v = max(dot(n, v), 1e-4);
    vec3 h = normalize(l + v);
    float a2 = s.roughness * s.roughness * s.roughness * s.roughness;
    vec3 lit = incident * n_dot_l;
    if (shaded_as(s, MODEL_METALLIC_ROUGHNESS)) {
        vec3 f0 = mix(vec3(0.04), s.albedo, s.metallic);
        vec3 f = f0 + (1.0 - f0) * pow5(1.0 - max(dot(v, h), 0.0));
        o.diffuse = (1.0 - f) / PI * lit;
        o.specular = f * distribution_ggx(max(dot(n, h), 0.0), a2) * visibility_smith(n_dot_v, n_dot_l, a2) * lit;
    } else if (shaded_as(s, MODEL_PBS)) {
        float specular = distribution_ggx(max(dot(n, h), 0.0), a2) * visibility_smith(n_dot_v, n_dot_l, a2);
        o.diffuse = (1.0 - s.specular) / PI * lit;
        o.specular = s.specular * specular * lit;
    } else if (shaded_as(s, MODEL_LAMBERT_PHONG)) {
        // The normalised Phong lobe (s + 1)/2π · cos^s α around the mirror direction, the
        // same lobe the pre-convolved maps integrate (so lights and IBL agree).
        float cos_alpha = max(dot(reflect(-v, n), l), 0.0);
        o.diffuse = lit / PI;
        o.specular = s.specular * ((s.shininess + 1.0) / (2.0 * PI)) * pow(cos_alpha, s.shininess) * incident;
    }
    return o;
}
