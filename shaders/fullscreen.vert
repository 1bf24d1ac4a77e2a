#version 460
// Two triangles exactly covering the viewport; uv (0,0) at the top-left pixel corner. The corners
// come from a vertex buffer (render/passes/fullscreen_quad.hpp says why).
layout(location = 0) in vec2 in_corner;
layout(location = 0) out vec2 out_uv;

void main() {
    vec2 uv = in_corner;
    out_uv = uv;
    gl_Position = vec4(uv * 2.0 - 1.0, 0.0, 1.0);
}
