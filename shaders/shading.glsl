// Everything that lights one point, shared by per-pixel (forward.frag) and per-vertex
// (forward.vert, Gouraud) evaluation: the environment (scaled by ambient occlusion) and
// every punctual light with its shadow.
#include "brdf.glsl"
#include "lights.glsl"
#include "shadow_sampling.glsl"

// `roughness_metallic`: the metallic-roughness texture's (g, b), 1 without one.
Surface material_surface(Material m, vec3 base, vec2 roughness_metallic) {
    Surface s;
    s.model = uint(m.model.x + 0.5);
    s.albedo = base;
    s.metallic = clamp(m.params.x * roughness_metallic.y, 0.0, 1.0);
    float roughness = s.model == MODEL_PBS ? 1.0 - m.model.w : m.params.y * roughness_metallic.x;
    s.roughness = clamp(roughness, 0.03, 1.0);
    s.specular = m.specular.rgb;
    s.shininess = m.model.y;
    s.ior = m.model.z;
    return s;
}

// The scene's punctual lights (render/passes/forward_pass.cpp, ≤ MAX_LIGHTS): a constant
// loop bound, so the loop unrolls and each light's uniform reads have a constant index.
layout(constant_id = 4) const uint SCENE_LIGHT_COUNT = MAX_LIGHTS;
// Light i's type in bits 2i…2i+1 (lights.glsl; render/passes/forward_pass.cpp): types are
// the scene's and fixed, so with the unrolled loop each light's code is its type's only.
layout(constant_id = 14) const uint SCENE_LIGHT_TYPES = 0xFFFFu;
uint scene_light_type(uint i) { return (SCENE_LIGHT_TYPES >> (2u * i)) & 3u; }

// The first kFlatLights lights, when directional, reach the fragment stage as flat varyings
// (forward.vert, write_flat_lights: the direction toward the light and its radiance, the
// same at every vertex) instead of two uniform reads, a normalisation and a product per
// pixel: lavapipe pays a uniform read per 8-pixel step, a flat varying is a register
// (docs/performance.md, "Directional lights by flat varyings"). FLAT_LIGHTS_IN /
// FLAT_LIGHTS_OUT: defined by the stage that reads / writes them.
const uint kFlatLights = 2u;
bool flat_light(uint i) { return i < kFlatLights && i < SCENE_LIGHT_COUNT && scene_light_type(i) == 0u; }
#ifdef FLAT_LIGHTS_IN
layout(location = 7) flat in vec3 in_flat_light_l[kFlatLights];
layout(location = 9) flat in vec3 in_flat_light_radiance[kFlatLights];
#endif
#ifdef FLAT_LIGHTS_OUT
layout(location = 7) flat out vec3 out_flat_light_l[kFlatLights];
layout(location = 9) flat out vec3 out_flat_light_radiance[kFlatLights];
void write_flat_lights() {
    for (uint i = 0u; i < kFlatLights; ++i) {
        vec3 l = vec3(0.0);
        vec3 radiance = flat_light(i) ? light_incidence(frame.lights[i], 0u, vec3(0.0), l) : vec3(0.0);
        out_flat_light_l[i] = l;
        out_flat_light_radiance[i] = radiance;
    }
}
#endif

// Light i's radiance arriving at p, and the direction l toward it.
vec3 incidence(uint i, vec3 p, out vec3 l) {
#ifdef FLAT_LIGHTS_IN
    if (flat_light(i)) {
        l = in_flat_light_l[i];
        return in_flat_light_radiance[i];
    }
#endif
    return light_incidence(frame.lights[i], scene_light_type(i), p, l);
}

Reflected shade(Surface s, vec3 p, vec3 n, vec3 v, float occlusion) {
    Reflected total = ablated(ABLATE_IBL) ? Reflected(vec3(0.0), vec3(0.0)) : environment_reflected(s, n, v);
    total.diffuse *= occlusion;
    total.specular *= occlusion;
    if (s.model >= MODEL_MIRROR || ablated(ABLATE_LIGHTS)) return total;
    uint count = ablated(UNDO_CONSTANT_LIGHT_LOOP) ? frame.counts.x : SCENE_LIGHT_COUNT;
    for (uint i = 0u; i < count; ++i) {
        vec3 l;
        vec3 incident = incidence(i, p, l);
        if (dot(n, l) <= 0.0) continue;
        incident *= light_shadow(i, p, n, l);  // the shadowed lights' visibility, strength applied
        Reflected r = direct_reflected(s, n, v, l, incident);
        total.diffuse += r.diffuse;
        total.specular += r.specular;
    }
    return total;
}
