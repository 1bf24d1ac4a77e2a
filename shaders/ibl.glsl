// Shared by the image-based-lighting precomputation kernels (docs/rendering.md,
// "Image-based lighting"): cube face directions, texel solid angles, the Hammersley
// sequence and GGX importance sampling.
const float IBL_PI = 3.14159265358979;

// Vulkan's cube face order (+X −X +Y −Y +Z −Z) and orientation: uv in [0,1] with v
// down the face, as the sampler maps a direction to (face, s, t).
vec3 cube_direction(uint face, vec2 uv) {
    vec2 st = uv * 2.0 - 1.0;
    vec3 d;
    if (face == 0u) d = vec3(1.0, -st.y, -st.x);
    else if (face == 1u) d = vec3(-1.0, -st.y, st.x);
    else if (face == 2u) d = vec3(st.x, 1.0, st.y);
    else if (face == 3u) d = vec3(st.x, -1.0, -st.y);
    else if (face == 4u) d = vec3(st.x, -st.y, 1.0);
    else d = vec3(-st.x, -st.y, -1.0);
    return normalize(d);
}

// Solid angle of the face rectangle [a, b] (face coordinates in [-1, 1]):
// the signed sum of atan(xy / sqrt(x² + y² + 1)) over its corners.
float corner_area(float x, float y) { return atan(x * y, sqrt(x * x + y * y + 1.0)); }
float texel_solid_angle(vec2 a, vec2 b) {
    return corner_area(a.x, a.y) - corner_area(a.x, b.y) - corner_area(b.x, a.y) + corner_area(b.x, b.y);
}
// Solid angle of texel `xy` on a face of `size` texels.
float texel_solid_angle(uvec2 xy, uint size) {
    vec2 a = vec2(xy) / float(size) * 2.0 - 1.0;
    return texel_solid_angle(a, a + 2.0 / float(size));
}

vec2 hammersley(uint i, uint n) {
    return vec2((float(i) + 0.5) / float(n), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// The unit direction at polar angle acos(cos_theta) and azimuth phi around n.
vec3 around(vec3 n, float cos_theta, float phi) {
    float sin_theta = sqrt(max(1.0 - cos_theta * cos_theta, 0.0));
    vec3 up = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(up, n));
    vec3 b = cross(n, t);
    return normalize((t * cos(phi) + b * sin(phi)) * sin_theta + n * cos_theta);
}

// A half vector drawn from the GGX distribution D(h)·(n·h) for alpha = roughness², around n.
vec3 importance_ggx(vec2 xi, float alpha, vec3 n) {
    float cos_theta = sqrt((1.0 - xi.y) / (1.0 + (alpha * alpha - 1.0) * xi.y));
    return around(n, cos_theta, 2.0 * IBL_PI * xi.x);
}

// A direction drawn from the normalised Phong lobe (s + 1)/2π · cos^s θ around r.
vec3 importance_phong(vec2 xi, float shininess, vec3 r) {
    return around(r, pow(max(xi.y, 1e-7), 1.0 / (shininess + 1.0)), 2.0 * IBL_PI * xi.x);
}

float ggx_distribution(float n_dot_h, float alpha2) {
    float d = n_dot_h * n_dot_h * (alpha2 - 1.0) + 1.0;
    return alpha2 / (IBL_PI * d * d);
}
