// Push constants of one draw (render/passes/forward_pass.cpp, ForwardPushConstants).
layout(push_constant) uniform Draw {
    mat4 model;
    vec4 normal_matrix[3];  // rows of inverse-transpose(mat3(model))
    uint eye_base;          // 0 in multiview; the eye in the two-pass fallback
    uint flags;             // DRAW_* bits
} draw;

const uint DRAW_DOUBLE_SIDED = 2u;  // the material is double-sided
// Gouraud, the lighting evaluated per vertex (render/draw_list.hpp DrawItem::per_vertex): a
// pipeline variant, not a per-draw flag. lavapipe runs both sides of a uniform branch, so a
// flag made every vertex of every draw run the whole shading, and every fragment
// interpolate the vertex lighting it then ignored.
layout(constant_id = 15) const bool SHADED_PER_VERTEX = false;
