// Minified textures are filtered through a mip chain (docs/rendering.md, "Textures"): a
// one-texel checkerboard seen from far enough that ~40 texels fall in a pixel renders as
// its average, not as the moiré of whichever texels a pixel centre happens to hit.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

class TextureMipTest : public VulkanTest {};

// A black and white checkerboard of `size`² one-texel squares, sRGB like every emissive map.
TextureImage checkerboard(uint32_t size) {
    TextureImage image{size, size, std::vector<uint8_t>(size_t(size) * size * 4, 255)};
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x)
            if ((x + y) % 2 == 1)
                for (int c = 0; c < 3; ++c) image.rgba8[(size_t(y) * size + x) * 4 + c] = 0;
    return image;
}

// A 1 m emissive square at the origin, facing the sphere view's eye 3 m away, that repeats
// a 64² checkerboard `repeats` times: nothing lights it, so each pixel is the texture's
// filtered value (linear: white 1, black 0, their average 0.5).
Scene checkered_square(float repeats) {
    Scene scene;
    add_emissive_square(scene, glm::vec3(0.0f), 1.0f, glm::vec3(1.0f));
    scene.images.push_back(checkerboard(64));
    Texture texture;
    texture.image = 0;
    texture.srgb = true;
    texture.mag_filter = FilterMode::Nearest;  // the base filter; minification uses the mips
    texture.min_filter = FilterMode::Nearest;
    scene.textures.push_back(texture);
    scene.materials.back().emissive_texture = 0;
    for (Vertex& v : scene.vertices) v.uv = (glm::vec2(v.position) + 0.5f) * repeats;
    return scene;
}

struct Spread {
    double mean = 0.0, worst = 0.0;  // of the red channel, worst = max |value − 0.5|
    int pixels = 0;
};

// Over the pixels well inside the square (it covers ≈ 27 of the 64 pixels across).
Spread inside_square(const StereoImages& images) {
    Spread s;
    const std::vector<float>& hdr = images.hdr[0];
    const int n = int(images.hdr_width), centre = n / 2;
    for (int y = centre - 8; y < centre + 8; ++y)
        for (int x = centre - 8; x < centre + 8; ++x) {
            const double r = hdr[(size_t(y) * n + x) * 4];
            s.mean += r;
            s.worst = std::max(s.worst, std::abs(r - 0.5));
            ++s.pixels;
        }
    s.mean /= s.pixels;
    return s;
}

TEST_F(TextureMipTest, AFarCheckerboardRendersAsItsAverage) {
    const Spread far = inside_square(render_sphere(ctx(), checkered_square(16.0f)));
    // ~38 texels per pixel: without mips single texels (0 or 1) would show.
    // Measured on lavapipe: mean 0.496, worst 0.004. Averaging in sRGB instead of linear
    // light would give 0.21.
    EXPECT_NEAR(far.mean, 0.5, 0.02);
    EXPECT_LT(far.worst, 0.03) << "mean " << far.mean;
}

TEST_F(TextureMipTest, AMagnifiedCheckerboardKeepsItsTexels) {
    // Control: 1/16 of the texture over the square, ≈ 7 pixels per texel, nearest
    // magnification: the base level is used and every pixel is black or white.
    const StereoImages images = render_sphere(ctx(), checkered_square(1.0f / 16.0f));
    const int n = int(images.hdr_width);
    int black = 0, white = 0;
    for (int y = n / 2 - 8; y < n / 2 + 8; ++y)
        for (int x = n / 2 - 8; x < n / 2 + 8; ++x) {
            const float r = images.hdr[0][(size_t(y) * n + x) * 4];
            black += r < 1e-3f ? 1 : 0;
            white += r > 1.0f - 1e-3f ? 1 : 0;
        }
    EXPECT_EQ(black + white, 256);
    EXPECT_GT(black, 32);
    EXPECT_GT(white, 32);
}

}  // namespace
}  // namespace parallax::testing
