#version 460
#extension GL_GOOGLE_include_directive : require
// Depth of the scene's opaque draws from a shadowed light, one cascade (layer) at a time
// (render/passes/shadow_casters.cpp).
#include "frame.glsl"

layout(push_constant) uniform ShadowDraw {
    mat4 model;
    uint matrix;  // cascade layer
} draw;

layout(location = 0) in vec3 in_position;

void main() {
    gl_Position = frame.shadows.cascades[draw.matrix] * (draw.model * vec4(in_position, 1.0));
}
