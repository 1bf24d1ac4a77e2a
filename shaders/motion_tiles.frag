#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Motion blur's velocity dilation, step 1 (render/passes/motion_tiles_pass.hpp): per tile of
// kTile × kTile render pixels, the fastest moving instance's motion there (object_velocity:
// rg the motion over the frame in uv, b its screen depth), a = 1 where any moves.
#include "frame.glsl"

layout(constant_id = 0) const uint kTile = 16;

layout(push_constant) uniform Params {
    uint eye_base;
    uint moved;  // 0: nothing moved, every tile is still (and nothing is read)
    uvec2 render_extent;
} params;
layout(set = 0, binding = 1) uniform sampler2DArray object_velocity;
layout(location = 0) out vec4 out_tile;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 first = ivec2(gl_FragCoord.xy) * int(kTile);
    ivec2 last = ivec2(params.render_extent) - 1;
    vec2 pixels = vec2(params.render_extent);
    vec4 fastest = vec4(0.0);
    float fastest_squared = -1.0;
    uint side = params.moved != 0u ? kTile : 0u;
    for (uint y = 0; y < side; ++y)
        for (uint x = 0; x < side; ++x) {
            vec4 v = texelFetch(object_velocity, ivec3(min(first + ivec2(x, y), last), eye), 0);
            float squared = dot(v.rg * pixels, v.rg * pixels);
            if (v.a > 0.0 && squared > fastest_squared) {
                fastest = vec4(v.rg, v.b, 1.0);
                fastest_squared = squared;
            }
        }
    out_tile = fastest;
}
