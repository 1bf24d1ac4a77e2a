// Push constants of one draw (render/passes/forward_pass.cpp, ForwardPushConstants).
layout(push_constant) uniform Draw {
    mat4 model;
    vec4 normal_matrix[3];  // rows of inverse-transpose(mat3(model))
    uint eye_base;          // 0 in multiview; the eye in the two-pass fallback
    uint flags;             // DRAW_* bits
} draw;

const uint DRAW_PER_VERTEX = 1u;    // Gouraud: the lighting is evaluated per vertex
const uint DRAW_DOUBLE_SIDED = 2u;  // the material is double-sided
