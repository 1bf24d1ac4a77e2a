// The tradeoff curve PNG: points, curve and labels are drawn inside the image; no points or
// a non-finite coordinate (the reference's infinite PSNR) is refused.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "runtime/tradeoff_plot.hpp"

namespace parallax {
namespace {

size_t inked(const RgbaImage& image, int x0, int y0, int x1, int y1) {
    size_t n = 0;
    for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) n += image.pixels[(size_t(y) * size_t(image.width) + size_t(x)) * 4] != 255;
    return n;
}

TEST(TradeoffPlot, DrawsEveryPointWithItsLabel) {
    const std::vector<CurvePoint> points = {{"cheap", 10.0, 20.0}, {"dear", 90.0, 40.0}};
    CurvePlotOptions options;
    options.title = "title";
    const RgbaImage image = draw_curve_plot(points, options);
    ASSERT_EQ(image.width, options.width);
    ASSERT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height) * 4);
    // The plot area spans the axes' whole ticks; both points lie inside it, so some pixels
    // right of the first point's marker (its label) are inked, and the title row is too.
    EXPECT_GT(inked(image, 0, 0, image.width, 30), 20u);
    EXPECT_GT(inked(image, 110, 60, image.width - 40, image.height - 70), 200u);
}

TEST(TradeoffPlot, RefusesNoPointsAndInfiniteCoordinates) {
    const CurvePlotOptions options;
    EXPECT_THROW(draw_curve_plot({}, options), std::invalid_argument);
    const double inf = std::numeric_limits<double>::infinity();
    EXPECT_THROW(draw_curve_plot({{"reference", 1.0, inf}}, options), std::invalid_argument);
}

TEST(TradeoffPlot, OnePointIsEnough) {
    EXPECT_NO_THROW(draw_curve_plot({{"only", 5.0, 30.0}}, CurvePlotOptions{}));
}

}  // namespace
}  // namespace parallax
