#version 460
#extension GL_GOOGLE_include_directive : require
// A flare sprite's texel from the procedural atlas, tinted and faded, added (additive
// blending) onto the glare image the composite adds before tone mapping.
#include "flare.glsl"

layout(set = 0, binding = 2) uniform sampler2D sprites;
layout(location = 0) in vec2 in_sprite_uv;
layout(location = 1) flat in uint in_shape;
layout(location = 2) flat in vec3 in_radiance;
layout(location = 0) out vec4 out_color;

void main() {
    vec2 uv = vec2((float(in_shape) + (in_sprite_uv.x * 0.5 + 0.5)) / float(kSpriteShapes), in_sprite_uv.y * 0.5 + 0.5);
    out_color = vec4(in_radiance * textureLod(sprites, uv, 0.0).rgb, 0.0);
}
