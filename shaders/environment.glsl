// Background radiance seen along a world direction: none (background colour), constant,
// environment map (OpenEXR lat-long or cube layout, docs/formats.md), or analytic sky.
// Needs frame.glsl and `environment_map` (sampler2D) bound by the including shader.

vec2 equirect_uv(vec3 d) {
    // OpenEXR LatLongMap: direction = (sin(lon)cos(lat), sin(lat), cos(lon)cos(lat)),
    // lon = +pi at the left edge (u = 0) and -pi at the right edge, lat = +pi/2 at the top row.
    float lon = atan(d.x, d.z);
    float lat = asin(clamp(d.y, -1.0, 1.0));
    return vec2(0.5 - lon / (2.0 * PI), 0.5 - lat / PI);
}

// OpenEXR CubeMap (ImfEnvmap.cpp, faceAndPixelPosition + pixelPosition): six N×N faces
// stacked top to bottom as +X −X +Y −Y +Z −Z. The major axis picks the face; the other two
// components over it, f in [−1, 1], give (column, row), with the face's first and last
// pixel centres at ±1 (OpenEXR scales by N − 1), so a bilinear fetch never reaches into
// the neighbouring face. `size` is the map's (N, 6N).
vec2 openexr_cube_uv(vec3 d, vec2 size) {
    vec3 a = abs(d);
    float face;
    vec2 f;
    if (a.x >= a.y && a.x >= a.z) {
        face = d.x > 0.0 ? 0.0 : 1.0;
        f = vec2(d.x > 0.0 ? d.z : -d.z, -d.y) / a.x;
    } else if (a.y >= a.z) {
        face = d.y > 0.0 ? 2.0 : 3.0;
        f = vec2(d.x, d.y > 0.0 ? -d.z : d.z) / a.y;
    } else {
        face = d.z > 0.0 ? 4.0 : 5.0;
        f = vec2(d.z > 0.0 ? -d.x : d.x, -d.y) / a.z;
    }
    vec2 pixel = (f * 0.5 + 0.5) * (size.x - 1.0);  // centre-indexed, within the face
    return (vec2(pixel.x, face * size.x + pixel.y) + 0.5) / size;
}

#include "environment_kind.glsl"

// Where direction d is in the map, by its layout (frame.environment.y: 0 lat-long, 1 cube).
vec2 environment_map_uv(vec3 d, sampler2D environment_map) {
    bool cube = ENVIRONMENT_LAYOUT == kEnvironmentFromTable ? frame.environment.y > 0.5 : ENVIRONMENT_LAYOUT == 1u;
    if (cube) return openexr_cube_uv(d, vec2(textureSize(environment_map, 0)));
    return equirect_uv(d);
}

vec3 analytic_sky(vec3 d) {
    vec3 sun = normalize(frame.sun_direction.xyz);
    float h = clamp(d.y, -1.0, 1.0);
    vec3 zenith = vec3(0.22, 0.40, 0.85);
    vec3 horizon = vec3(0.75, 0.82, 0.92);
    vec3 ground = vec3(0.28, 0.26, 0.24);
    // One power and one mix for both halves (lavapipe evaluates both sides of a ?:), and
    // the glow's eighth power by three squarings (pow is exp2(8·log2 c) there).
    bool up = h >= 0.0;
    vec3 sky = mix(horizon, up ? zenith : ground, pow(abs(h), up ? 0.45 : 0.35));
    float c = max(dot(d, sun), 0.0);
    float c2 = c * c, c4 = c2 * c2;
    sky += vec3(1.0, 0.9, 0.7) * (0.6 * (c4 * c4));        // glow around the sun
    sky += vec3(1.0, 0.95, 0.85) * (c > 0.99989 ? 40.0 : 0.0); // ~0.85 degree disc
    return sky;
}

vec3 environment_radiance(vec3 d, sampler2D environment_map) {
    uint kind = environment_kind();
    if (kind == 1u) return frame.ambient.rgb;
    if (kind == 2u) return textureLod(environment_map, environment_map_uv(d, environment_map), 0.0).rgb * frame.environment.x;
    if (kind == 3u) return analytic_sky(d) * frame.environment.x;
    return frame.background.rgb;
}
