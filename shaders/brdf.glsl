// Reflectance models and the image-based lighting of the forward shaders (docs/rendering.md).
layout(set = 0, binding = 2) uniform samplerCube irradiance_map;   // E/π
layout(set = 0, binding = 3) uniform samplerCube prefiltered_map;  // GGX, mip = roughness × (levels − 1)
layout(set = 0, binding = 4) uniform sampler2D brdf_lut;           // (n·v, roughness) → (A, B)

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

