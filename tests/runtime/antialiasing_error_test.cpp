// The anti-aliasing tradeoff's measures on images with known answers: the sRGB decode, the
// supersampled reference's box average, the silhouette mask from depth, and the shimmer of
// a turn (runtime/antialiasing_error.hpp).
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/runtime/image_testing.hpp"

#include "runtime/antialiasing_error.hpp"

namespace parallax {
namespace {

using testing::grey;

TEST(AntialiasingError, SrgbDecodeHitsTheEndpointsAndTheMidGrey) {
    const std::vector<float> d = decode_srgb(std::vector<uint8_t>{0, 188, 255, 128});
    EXPECT_EQ(d[0], 0.0f);
    EXPECT_NEAR(d[1], 0.5029, 1e-3);  // sRGB 188 is linear ½ within one code
    EXPECT_FLOAT_EQ(d[2], 1.0f);
    EXPECT_NEAR(d[3], 128.0 / 255.0, 1e-6);  // alpha stays linear
}

// 4×2 → 2×1 at factor 2: each output pixel is the mean of its block; a constant stays itself.
TEST(AntialiasingError, BoxDownsampleAveragesEachBlock) {
    std::vector<float> image(4 * 2 * 4, 0.0f);
    const float left[4] = {0.0f, 1.0f, 0.0f, 1.0f}, right[4] = {2.0f, 2.0f, 2.0f, 6.0f};
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x) image[size_t(y * 4 + x) * 4] = x < 2 ? left[y * 2 + x] : right[y * 2 + x - 2];
    const std::vector<float> out = box_downsample(image, 4, 2, 2);
    ASSERT_EQ(out.size(), 2u * 4u);
    EXPECT_FLOAT_EQ(out[0], 0.5f);
    EXPECT_FLOAT_EQ(out[4], 3.0f);
    const std::vector<float> flat = box_downsample(grey(16, 0.25f), 4, 4, 4);
    EXPECT_FLOAT_EQ(flat[0], 0.25f);
    EXPECT_FLOAT_EQ(flat[3], 1.0f);
    EXPECT_THROW(box_downsample(image, 4, 2, 3), std::invalid_argument);
}

// An 8×4 reverse-Z depth image at factor 2 (a 4×2 mask): a tilted plane (depth changing
// smoothly, < 10 % per footprint) is no silhouette; a step to a surface twice as far is one
// exactly in the footprints that touch it, including the one whose edge it lies on; sky
// beside geometry is one, sky beside sky is not.
TEST(AntialiasingError, SilhouetteMaskMarksTheFootprintsADepthStepCrosses) {
    std::vector<float> slope(8 * 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) slope[size_t(y * 8 + x)] = 0.5f * (1.0f + 0.01f * float(x));
    for (float m : silhouette_mask(slope, 8, 4, 2)) EXPECT_EQ(m, 0.0f);

    std::vector<float> step(8 * 4);
    for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 8; ++x) step[size_t(y * 8 + x)] = x < 4 ? 0.5f : 0.25f;  // twice as far from x = 4
    const std::vector<float> mask = silhouette_mask(step, 8, 4, 2);
    for (int y = 0; y < 2; ++y)
        for (int x = 0; x < 4; ++x)
            EXPECT_EQ(mask[size_t(y * 4 + x)], x == 1 ? 1.0f : 0.0f) << x << "," << y;  // block 1 reaches x = 4

    std::vector<float> sky(8 * 4, 0.0f);
    for (float m : silhouette_mask(sky, 8, 4, 2)) EXPECT_EQ(m, 0.0f);
    sky[0] = 0.5f;
    EXPECT_EQ(silhouette_mask(sky, 8, 4, 2)[0], 1.0f);
    EXPECT_EQ(silhouette_mask(sky, 8, 4, 2)[1], 0.0f);
}

// Still reference, test flickering by 0.1 on one of four pixels: RMS √(0.1²/4). Where the
// reference itself changes, the pixel is not still and does not count.
TEST(AntialiasingError, ShimmerIsTheTestsChangeWhereTheReferenceHoldsStill) {
    const std::vector<float> still = grey(4, 0.5f);
    std::vector<float> flicker = still;
    flicker[0] = flicker[1] = flicker[2] = 0.6f;
    ShimmerAccumulator shimmer;
    shimmer.add(still, still, still, still);
    EXPECT_EQ(shimmer.rms(), 0.0);
    shimmer.add(still, still, still, flicker);
    EXPECT_EQ(shimmer.still_pixels(), 8u);
    EXPECT_NEAR(shimmer.rms(), std::sqrt(0.01 / 8.0), 1e-6);

    ShimmerAccumulator moving;
    moving.add(still, flicker, still, flicker);  // the reference changes there too: true motion
    EXPECT_EQ(moving.still_pixels(), 3u);
    EXPECT_EQ(moving.pixels(), 4u);
    EXPECT_EQ(moving.rms(), 0.0);
    EXPECT_THROW(moving.add(still, still, still, grey(3, 0.5f)), std::invalid_argument);
}

}  // namespace
}  // namespace parallax
