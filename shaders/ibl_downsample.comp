#version 460
#extension GL_GOOGLE_include_directive : require
// One mip of a cube from the level above: each texel is the solid-angle-weighted mean of
// its 2×2 children, so Σ radiance·solid angle over a face is the same at every level
// (the irradiance kernel integrates a coarse level exactly).
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 0, rgba16f) uniform readonly image2DArray source;
layout(set = 0, binding = 1, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform Params { uint size; } params;  // of the target level

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.size || id.y >= params.size) return;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint j = 0u; j < 2u; ++j) {
        for (uint i = 0u; i < 2u; ++i) {
            uvec2 child = id.xy * 2u + uvec2(i, j);
            float w = texel_solid_angle(child, params.size * 2u);
            sum += imageLoad(source, ivec3(child, id.z)).rgb * w;
            weight += w;
        }
    }
    imageStore(target, ivec3(id), vec4(sum / weight, 1.0));
}
