#version 460
#extension GL_GOOGLE_include_directive : require
// Depth of the scene's opaque draws from a shadowed light (render/passes/shadow_casters.cpp):
// one cascade layer at a time, or the spot light's map.
#include "frame.glsl"

layout(push_constant) uniform ShadowDraw {
    mat4 model;
    uint matrix;  // cascade layer 0 … 7, or 8: the spot light's map (kSpotShadowMatrix)
} draw;

layout(location = 0) in vec3 in_position;

void main() {
    mat4 light = draw.matrix < 8u ? frame.shadows.cascades[draw.matrix] : frame.spot_shadow.view_projection;
    gl_Position = light * (draw.model * vec4(in_position, 1.0));
}
