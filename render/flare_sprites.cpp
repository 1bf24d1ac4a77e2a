#include "render/flare_sprites.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace parallax {
namespace {

using Rgb = std::array<float, 3>;

float smoothstep(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// (x, y) in [-1, 1] over the sprite; r = distance from its centre.
Rgb star_glow(float x, float y) {
    const float r = std::hypot(x, y);
    const float angle = std::atan2(y, x);
    const float rays = std::pow(std::abs(std::cos(3.0f * angle)), 24.0f) * 0.6f;
    const float glow = std::exp(-r * r * 18.0f) + rays * std::exp(-r * 3.0f);
    const float v = glow * (1.0f - smoothstep(0.7f, 1.0f, r));
    return {v, v, v};
}

Rgb disc(float x, float y) {
    const float v = 0.7f * (1.0f - smoothstep(0.75f, 0.95f, std::hypot(x, y)));
    return {v, v, v};
}

// Red outside, blue inside, as a lens's dispersion spreads a ghost's edge.
Rgb ring(float x, float y) {
    const float r = std::hypot(x, y);
    auto band = [r](float radius) { return std::exp(-std::pow((r - radius) / 0.06f, 2.0f)); };
    return {band(0.80f), band(0.76f), band(0.72f)};
}

Rgb hexagon(float x, float y) {
    const float ax = std::abs(x), ay = std::abs(y);
    const float d = std::max(ax * 0.8660254f + ay * 0.5f, ay);  // 1 on a flat-topped hexagon's edge
    const float v = 0.5f * (1.0f - smoothstep(0.78f, 0.92f, d)) * (0.6f + 0.4f * d);
    return {v, v, v};
}

uint8_t to_unorm(float v) { return uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); }

}  // namespace

SpriteAtlas make_flare_sprite_atlas() {
    SpriteAtlas atlas;
    atlas.width = kFlareSpriteSize * kFlareSpriteShapes;
    atlas.height = kFlareSpriteSize;
    atlas.rgba.resize(size_t(atlas.width) * atlas.height * 4);
    Rgb (*const shapes[kFlareSpriteShapes])(float, float) = {star_glow, disc, ring, hexagon};
    for (uint32_t row = 0; row < atlas.height; ++row) {
        for (uint32_t col = 0; col < atlas.width; ++col) {
            const uint32_t shape = col / kFlareSpriteSize;
            const float x = (float(col % kFlareSpriteSize) + 0.5f) / float(kFlareSpriteSize) * 2.0f - 1.0f;
            const float y = (float(row) + 0.5f) / float(kFlareSpriteSize) * 2.0f - 1.0f;
            const Rgb c = shapes[shape](x, y);
            uint8_t* texel = &atlas.rgba[(size_t(row) * atlas.width + col) * 4];
            for (int i = 0; i < 3; ++i) texel[i] = to_unorm(c[size_t(i)]);
            texel[3] = 255;
        }
    }
    return atlas;
}

}  // namespace parallax
