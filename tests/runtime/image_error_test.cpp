// The tradeoff's image metrics on images whose errors are known exactly.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "tests/runtime/image_testing.hpp"

#include "runtime/image_error.hpp"

namespace parallax {
namespace {

using testing::grey;

ImageError error_of(const std::vector<float>& reference, const std::vector<float>& test) {
    ImageErrorAccumulator acc;
    acc.add(reference, test);
    return acc.result();
}

TEST(ImageError, IdenticalImagesHaveNoError) {
    const std::vector<float> a = grey(16, 0.3f);
    const ImageError e = error_of(a, a);
    EXPECT_EQ(e.rmse, 0.0);
    EXPECT_EQ(e.psnr_db, std::numeric_limits<double>::infinity());
    EXPECT_EQ(e.visible_fraction, 0.0);
    EXPECT_EQ(e.pixels, 16u);
}

TEST(ImageError, UniformOffsetGivesItsRmseAndPsnr) {
    // 0.25 and 0.125 are exact in float: RMSE 0.125, PSNR 20 log10(1 / 0.125) = 18.0618 dB.
    const ImageError e = error_of(grey(10, 0.25f), grey(10, 0.375f));
    EXPECT_DOUBLE_EQ(e.rmse, 0.125);
    EXPECT_NEAR(e.psnr_db, 18.061799739838872, 1e-12);
    EXPECT_EQ(e.visible_fraction, 1.0);
}

TEST(ImageError, OneChannelOfOnePixelAveragesOverEveryChannel) {
    std::vector<float> test = grey(4, 0.5f);
    test[0] = 1.0f;  // R of pixel 0 off by 0.5: RMSE = sqrt(0.25 / 12), alpha ignored
    test[7] = 0.0f;  // alpha of pixel 1: not counted
    const ImageError e = error_of(grey(4, 0.5f), test);
    EXPECT_DOUBLE_EQ(e.rmse, std::sqrt(0.25 / 12.0));
    EXPECT_NEAR(e.psnr_db, 20.0 * std::log10(1.0 / std::sqrt(0.25 / 12.0)), 1e-12);
    EXPECT_DOUBLE_EQ(e.visible_fraction, 0.25);
}

TEST(ImageError, VisibleMeansTwoPercentOfLuminanceAboveTheFloor) {
    // Grey 0.5: visible above 0.01. Grey 0.01 (below the 0.05 floor): above 0.001.
    const std::vector<float> reference = {0.5f, 0.5f, 0.5f, 1, 0.5f, 0.5f, 0.5f, 1,
                                          0.01f, 0.01f, 0.01f, 1, 0.01f, 0.01f, 0.01f, 1};
    const std::vector<float> test = {0.509f, 0.509f, 0.509f, 1, 0.511f, 0.511f, 0.511f, 1,
                                     0.0109f, 0.0109f, 0.0109f, 1, 0.0112f, 0.0112f, 0.0112f, 1};
    EXPECT_DOUBLE_EQ(error_of(reference, test).visible_fraction, 0.5);
}

TEST(ImageError, TwoImagesAddUpLikeOne) {
    const std::vector<float> a = grey(3, 0.2f), b = grey(5, 0.4f), a2 = grey(3, 0.3f), b2 = grey(5, 0.4f);
    ImageErrorAccumulator acc;
    acc.add(a, a2);
    acc.add(b, b2);
    const ImageError e = acc.result();
    EXPECT_EQ(e.pixels, 8u);
    EXPECT_NEAR(e.rmse, std::sqrt(3 * 3 * double(0.3f - 0.2f) * double(0.3f - 0.2f) / 24.0), 1e-9);
    EXPECT_DOUBLE_EQ(e.visible_fraction, 3.0 / 8.0);
}

TEST(ImageError, MismatchedSizesThrow) {
    ImageErrorAccumulator acc;
    EXPECT_THROW(acc.add(grey(2, 0.f), grey(3, 0.f)), std::invalid_argument);
    const std::vector<float> odd(6, 0.0f);
    EXPECT_THROW(acc.add(odd, odd), std::invalid_argument);
}

// Weights: pixel 0 off by 0.1 (visible), pixel 1 exact. Weighing pixel 0 by 1 and pixel 1
// by 3 gives the mean squared error 0.01·1 / 4 and a visible fraction of 1/4; weight 0 on
// the wrong pixel hides it; equal weights are the unweighted result whatever their size.
TEST(ImageError, WeightsAverageTheErrorAndTheVisibleFraction) {
    std::vector<float> reference = grey(2, 0.5f), test = grey(2, 0.5f);
    for (int c = 0; c < 3; ++c) test[size_t(c)] = 0.6f;
    auto weighted = [&](std::vector<float> w) {
        ImageErrorAccumulator acc;
        acc.add(reference, test, w);
        return acc.result();
    };
    const double d = double(0.6f) - double(0.5f);
    const ImageError e = weighted({1.0f, 3.0f});
    EXPECT_NEAR(e.rmse, std::sqrt(d * d / 4.0), 1e-12);
    EXPECT_DOUBLE_EQ(e.visible_fraction, 0.25);
    EXPECT_EQ(e.pixels, 2u);
    EXPECT_EQ(weighted({0.0f, 1.0f}).rmse, 0.0);
    EXPECT_EQ(weighted({0.0f, 1.0f}).visible_fraction, 0.0);
    const ImageError plain = error_of(reference, test);
    EXPECT_NEAR(weighted({7.0f, 7.0f}).rmse, plain.rmse, 1e-12);
    EXPECT_DOUBLE_EQ(weighted({7.0f, 7.0f}).visible_fraction, plain.visible_fraction);
    EXPECT_EQ(weighted({0.0f, 0.0f}).rmse, 0.0);  // nothing counts: no error, not NaN
}

TEST(ImageError, BadWeightsThrow) {
    ImageErrorAccumulator acc;
    const std::vector<float> image = grey(2, 0.5f);
    EXPECT_THROW(acc.add(image, image, std::vector<float>{1.0f}), std::invalid_argument);
    EXPECT_THROW(acc.add(image, image, std::vector<float>{1.0f, -1.0f}), std::invalid_argument);
    EXPECT_THROW(acc.add(image, image, std::vector<float>{1.0f, NAN}), std::invalid_argument);
}

TEST(ImageError, RelativeLuminanceUsesRec709Weights) {
    const float r[3] = {1, 0, 0}, g[3] = {0, 1, 0}, b[3] = {0, 0, 1}, w[3] = {1, 1, 1};
    EXPECT_DOUBLE_EQ(relative_luminance(r), 0.2126);
    EXPECT_DOUBLE_EQ(relative_luminance(g), 0.7152);
    EXPECT_DOUBLE_EQ(relative_luminance(b), 0.0722);
    EXPECT_NEAR(relative_luminance(w), 1.0, 1e-12);
}

}  // namespace
}  // namespace parallax
