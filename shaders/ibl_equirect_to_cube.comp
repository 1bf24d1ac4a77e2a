#version 460
#extension GL_GOOGLE_include_directive : require
// Environment → cube face texels: each texel is the solid-angle-weighted mean of
// grid×grid radiance samples over its footprint (not one point sample), so a source
// pixel smaller than a texel keeps its energy (a one-pixel light source stays a light).
// The radiance is environment.glsl's, so the background and the lighting agree, and a
// map in either layout (lat-long or OpenEXR cube) goes through this one kernel.
#include "frame.glsl"
#include "environment.glsl"
#include "ibl.glsl"

layout(local_size_x = 8, local_size_y = 8) in;
layout(set = 0, binding = 1) uniform sampler2D environment_map;
layout(set = 0, binding = 2, rgba16f) uniform writeonly image2DArray target;
layout(push_constant) uniform Params { uint size; uint grid; } params;

void main() {
    uvec3 id = gl_GlobalInvocationID;
    if (id.x >= params.size || id.y >= params.size) return;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint j = 0u; j < params.grid; ++j) {
        for (uint i = 0u; i < params.grid; ++i) {
            vec2 uv = (vec2(id.xy) + (vec2(i, j) + 0.5) / float(params.grid)) / float(params.size);
            vec2 st = uv * 2.0 - 1.0;
            float w = pow(1.0 + dot(st, st), -1.5);  // dω / d(face area)
            sum += environment_radiance(cube_direction(id.z, uv), environment_map) * w;
            weight += w;
        }
    }
    imageStore(target, ivec3(id), vec4(sum / weight, 1.0));
}
