#version 460
#extension GL_GOOGLE_include_directive : require
// Diffuse irradiance by brute force: for each output direction n, the sum over every texel
// of a coarse source level of radiance × solid angle × max(n·ω, 0), divided by π — the
// map holds E(n)/π, the radiance a white Lambertian surface reflects (1 in a furnace of 1).
// Deterministic and exact for the source level (no sampling noise, no lost small lights).
// The same sum with the normalised Phong lobe (s + 1)/2π · max(n·ω, 0)^s gives the wide
// levels of the Phong chain; s = 1 is the irradiance (2/2π · cos = cos/π).
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2DArray source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform Params { uint size; uint source_size; float shininess; } params;

const uint MAX_SOURCE = 32u;
shared float solid_angle[MAX_SOURCE * MAX_SOURCE];  // per face texel, the same on every face

void main() {
    uint s = min(params.source_size, MAX_SOURCE);
    for (uint k = gl_LocalInvocationIndex; k < s * s; k += 64u) solid_angle[k] = texel_solid_angle(uvec2(k % s, k / s), s);
    barrier();
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.size || id.y >= params.size) return;
    vec3 n = cube_direction(id.z, (vec2(id.xy) + 0.5) / float(params.size));
    vec3 sum = vec3(0.0);
    for (uint face = 0u; face < 6u; ++face) {
        for (uint y = 0u; y < s; ++y) {
            for (uint x = 0u; x < s; ++x) {
                vec3 w = cube_direction(face, (vec2(x, y) + 0.5) / float(s));
                float c = dot(n, w);
                if (c <= 0.0) continue;
                sum += imageLoad(source, ivec3(x, y, face)).rgb * (solid_angle[y * s + x] * pow(c, params.shininess));
            }
        }
    }
    imageStore(target, ivec3(id), vec4(sum * (params.shininess + 1.0) / (2.0 * IBL_PI), 1.0));
}
