#version 460
#extension GL_EXT_multiview : require
#extension GL_GOOGLE_include_directive : require
// One quad per sprite (instance = sprite, 6 vertices), per eye: the light's position is
// projected with this eye's view-projection and the line runs through this eye's image
// centre. The fade — visibility × distance from the centre — is computed here once per
// sprite: visibility is the fraction of a 4×4 grid of depth texels around the light's
// projected position that see the sky (reverse-Z: depth 0 = nothing drawn), so the flare
// vanishes behind an occluder and as the light leaves the image.
#include "frame.glsl"
#include "flare.glsl"

layout(set = 0, binding = 1) uniform sampler2DArray depth;
layout(location = 0) out vec2 out_sprite_uv;  // [-1, 1] over the quad
layout(location = 1) flat out uint out_shape;
layout(location = 2) flat out vec3 out_radiance;

const float kVisibilityRadiusPx = 2.0;  // the depth grid spans ±2 render pixels

float visibility(vec2 light_uv, uint eye) {
    vec2 extent = vec2(params.render_extent);
    float seen = 0.0;
    for (int y = 0; y < 4; ++y) {
        for (int x = 0; x < 4; ++x) {
            vec2 p = light_uv * extent + (vec2(x, y) - 1.5) * (kVisibilityRadiusPx / 1.5);
            if (any(lessThan(p, vec2(0.0))) || any(greaterThanEqual(p, extent))) continue;  // off the image
            seen += texelFetch(depth, ivec3(p, eye), 0).r <= 0.0 ? 1.0 : 0.0;
        }
    }
    return seen / 16.0;
}

void main() {
    uint eye = gl_ViewIndex + params.eye_base;
    uint sprite = gl_InstanceIndex;
    vec2 corner = vec2((0x32 >> gl_VertexIndex) & 1, (0x2C >> gl_VertexIndex) & 1) * 2.0 - 1.0;  // 2 triangles
    out_sprite_uv = corner;
    out_shape = kSpriteShape[sprite];
    Eye e = frame.eyes[eye];
    vec4 clip = e.view_projection * vec4(params.toward_light.xyz, 0.0);  // a point at infinity
    if (clip.w <= 1e-6) {  // behind the eye: no flare
        out_radiance = vec3(0.0);
        gl_Position = vec4(2.0, 2.0, 0.0, 1.0);
        return;
    }
    vec2 light = clip.xy / clip.w;  // NDC; the image centre is 0
    float from_centre = length(light) * 0.70710678;  // 1 at the image's corners
    float fade = visibility(light * 0.5 + 0.5, eye) * clamp(1.0 - from_centre, 0.0, 1.0);
    out_radiance = params.radiance.rgb * params.intensity * fade * kSpriteTint[sprite];
    vec2 position = light * kSpriteT[sprite];
    // Half-size: the sprite's angle in NDC units of this eye (2 / tangent span per axis).
    vec4 t = e.tan_fov;  // left, right, up, down
    float size = tan(radians(kSpriteSizeDeg[sprite]));
    vec2 half_size = 2.0 * size / vec2(t.y - t.x, t.z - t.w);
    // The quad is cut to the image here (its uv with it), so no primitive is ever clipped:
    // lavapipe draws a clipped primitive of a multiview draw into view 0 with view 1's
    // vertex outputs (docs/rendering.md, "Multiview on lavapipe"). An axis-aligned quad
    // stays a quad, and the uv stays linear in position, so the cut is exact.
    vec2 ndc = position + corner * half_size;
    vec2 inside = clamp(ndc, vec2(-1.0), vec2(1.0));
    out_sprite_uv = corner + (inside - ndc) / half_size;
    // The glare image's viewport is ceil(render / 4) texels, a little more than render / 4
    // pixels: map render-image NDC onto it so the composite's read lands on the right pixel.
    vec2 cover = vec2(params.render_extent) / (4.0 * vec2((params.render_extent + 3u) / 4u));
    gl_Position = vec4((inside * 0.5 + 0.5) * cover * 2.0 - 1.0, 0.0, 1.0);
}
