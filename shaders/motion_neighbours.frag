#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// Motion blur's velocity dilation, step 2 (render/passes/motion_tiles_pass.hpp): per tile,
// the fastest of its own and its eight neighbours' movers, so a still pixel up to one tile
// from a moving instance learns the motion whose trail may pass over it.
#include "frame.glsl"

layout(push_constant) uniform Params {
    uint eye_base;
    uint pad;
    uvec2 render_extent;
    uvec2 tiles;  // this eye's rendered tiles
} params;
layout(set = 0, binding = 1) uniform sampler2DArray motion_tiles;
layout(location = 0) out vec4 out_tile;

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    ivec2 tile = ivec2(gl_FragCoord.xy);
    ivec2 last = ivec2(params.tiles) - 1;
    vec4 fastest = vec4(0.0);
    float fastest_squared = -1.0;
    for (int j = 0; j < 9; ++j) {
        vec4 v = texelFetch(motion_tiles, ivec3(clamp(tile + ivec2(j % 3, j / 3) - 1, ivec2(0), last), eye), 0);
        vec2 pixels = v.rg * vec2(params.render_extent);
        float squared = dot(pixels, pixels);
        if (v.a > 0.0 && squared > fastest_squared) {
            fastest = v;
            fastest_squared = squared;
        }
    }
    out_tile = fastest;
}
