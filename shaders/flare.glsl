// Lens flare (section 4.2 of the digest), shared by flare.vert and flare.frag: the sprite
// billboards placed along the line from the light's screen position through the image
// centre. Sprite k sits at centre + t_k · (light − centre) (t = 1: on the light; t < 0:
// the ghosts mirrored through the centre, as a lens's internal reflections are), with a
// size in degrees of visual angle, a shape from the atlas and a tint.
const uint kFlareSprites = 7;
const uint kSpriteShapes = 4;  // atlas columns: 0 star glow, 1 disc, 2 ring, 3 hexagon (render/flare_sprites.cpp)
const float kSpriteT[kFlareSprites] = float[](1.0, 0.55, 0.25, -0.2, -0.45, -0.75, -1.1);
const float kSpriteSizeDeg[kFlareSprites] = float[](6.0, 1.2, 2.2, 0.9, 3.2, 1.6, 4.5);  // half-size
const uint kSpriteShape[kFlareSprites] = uint[](0, 1, 2, 1, 3, 2, 3);
const vec3 kSpriteTint[kFlareSprites] = vec3[](vec3(0.30, 0.28, 0.25), vec3(0.05, 0.08, 0.12), vec3(0.06, 0.05, 0.03),
                                              vec3(0.10, 0.06, 0.03), vec3(0.03, 0.05, 0.08), vec3(0.05, 0.08, 0.05),
                                              vec3(0.02, 0.03, 0.05));

layout(push_constant) uniform Params {
    uint eye_base;
    float intensity;
    uvec2 render_extent;  // the rendered part of the full-size render images
    vec4 toward_light;    // xyz: unit direction toward the flare's light (world)
    vec4 radiance;        // rgb: the light's colour × intensity
} params;
