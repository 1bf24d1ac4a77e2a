// The tradeoff curve PNG: title, axis names, tick values and the legend are drawn where the
// layout says; point numbers never cover each other or a marker, even for a crowded ladder;
// no points or a non-finite coordinate (the reference's infinite PSNR) is refused.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "runtime/tradeoff_plot.hpp"

namespace parallax {
namespace {

bool overlaps(const PlotRect& a, const PlotRect& b) {
    return a.left <= b.right && b.left <= a.right && a.top <= b.bottom && b.top <= a.bottom;
}

CurvePlotOptions labelled_options() {
    CurvePlotOptions options;
    options.title = "tradeoff shadows: test scene";
    options.x_label = "shadow + forward GPU ms (median)";
    options.y_label = "PSNR dB";
    return options;
}

// A ladder like the shadow one: several settings of nearly equal cost and error.
std::vector<CurvePoint> crowded_ladder() {
    return {{"1x512 r0", 88.0, 26.8}, {"1x1024 r1", 104.0, 27.4}, {"1x2048 r1", 114.0, 31.3},
            {"2x1024 r1", 114.5, 35.8}, {"2x2048 r1", 127.0, 39.7}, {"4x1024 r1", 133.0, 40.1},
            {"4x1024 r2", 134.0, 40.3}, {"4x2048 r1", 148.0, 44.8}, {"4x2048 r2", 184.0, 42.6},
            {"4x4096 r1", 266.0, 51.8}, {"4x4096 r2", 294.0, 48.6}};
}

TEST(TradeoffPlot, TitleAxisNamesAndLegendAreDrawnWhereTheLayoutPutsThem) {
    const auto points = crowded_ladder();
    const CurvePlotOptions options = labelled_options();
    const CurvePlotLayout layout = layout_curve_plot(points, options);
    const RgbaImage image = draw_curve_plot(points, options);
    ASSERT_EQ(image.width, options.width);
    ASSERT_EQ(image.pixels.size(), size_t(image.width) * size_t(image.height) * 4);
    // Text strokes ink roughly a fifth of a glyph box; a missing string inks none.
    const auto expect_text = [&](const PlotRect& r, const char* what) {
        const size_t area = size_t(r.right - r.left + 1) * size_t(r.bottom - r.top + 1);
        EXPECT_GT(inked_pixels(image, r), area / 12) << what;
    };
    expect_text(layout.title, "title");
    expect_text(layout.x_label, "x-axis name");
    expect_text(layout.y_label, "y-axis name");
    expect_text(layout.legend, "legend");
    // Tick values under the x axis and left of the y axis.
    EXPECT_GT(inked_pixels(image, {layout.plot.left, layout.plot.bottom + 6, layout.plot.right, layout.plot.bottom + 26}), 50u);
    EXPECT_GT(inked_pixels(image, {40, layout.plot.top, layout.plot.left - 6, layout.plot.bottom}), 50u);
    // The title region holds nothing but the title: blank it and the region is blank.
    CurvePlotOptions untitled = options;
    untitled.title.clear();
    EXPECT_EQ(inked_pixels(draw_curve_plot(points, untitled), layout.title), 0u);
}

TEST(TradeoffPlot, NumbersCoverNoOtherNumberMarkerOrLegend) {
    for (const auto& points : {crowded_ladder(),
                               // Worse than any real ladder: twelve settings within a pixel or two.
                               std::vector<CurvePoint>(12, CurvePoint{"same", 50.0, 30.0})}) {
        const CurvePlotLayout layout = layout_curve_plot(points, labelled_options());
        ASSERT_EQ(layout.numbers.size(), points.size());
        for (size_t i = 0; i < points.size(); ++i) {
            EXPECT_FALSE(overlaps(layout.numbers[i], layout.legend)) << i;
            EXPECT_GE(layout.numbers[i].left, layout.plot.left) << i;
            EXPECT_LE(layout.numbers[i].right, layout.plot.right) << i;
            for (size_t j = 0; j < points.size(); ++j) {
                EXPECT_FALSE(overlaps(layout.numbers[i], layout.markers[j])) << i << " covers marker " << j;
                if (j != i) {
                    EXPECT_FALSE(overlaps(layout.numbers[i], layout.numbers[j])) << i << " covers number " << j;
                }
            }
        }
    }
}

TEST(TradeoffPlot, ALongLadderGrowsTheImageToHoldItsLegend) {
    std::vector<CurvePoint> points;
    for (int i = 0; i < 40; ++i)
        points.push_back({"N 64 M 8 interleaved 1/4", 10.0 + i, 30.0 + 0.5 * i, "series " + std::to_string(i % 8)});
    const CurvePlotOptions options = labelled_options();  // 640 px tall: 48 legend rows do not fit
    const CurvePlotLayout layout = layout_curve_plot(points, options);
    const RgbaImage image = draw_curve_plot(points, options);
    EXPECT_GT(layout.height, options.height);
    EXPECT_EQ(image.height, layout.height);
    EXPECT_LT(layout.legend.bottom, image.height);
    // The legend's last row is drawn: ink just above its bottom edge.
    EXPECT_GT(inked_pixels(image, {layout.legend.left + 2, layout.legend.bottom - 20, layout.legend.right - 2,
                                   layout.legend.bottom - 2}),
              50u);
}

TEST(TradeoffPlot, ALogCostAxisPutsEqualRatiosAtEqualDistances) {
    const std::vector<CurvePoint> points{{"a", 10.0, 30.0}, {"b", 100.0, 40.0}, {"c", 1000.0, 50.0}};
    CurvePlotOptions options = labelled_options();
    options.log_x = true;
    const CurvePlotLayout layout = layout_curve_plot(points, options);
    const auto centre = [&](size_t i) { return (layout.markers[i].left + layout.markers[i].right) / 2; };
    EXPECT_NEAR(centre(1) - centre(0), centre(2) - centre(1), 1);
    EXPECT_GT(centre(1) - centre(0), (layout.plot.right - layout.plot.left) / 3);
    // Tick values are drawn under the axis.
    const RgbaImage image = draw_curve_plot(points, options);
    EXPECT_GT(inked_pixels(image, {layout.plot.left, layout.plot.bottom + 6, layout.plot.right, layout.plot.bottom + 26}), 50u);
    EXPECT_THROW(draw_curve_plot({{"free", 0.0, 30.0}, {"a", 10.0, 30.0}}, options), std::invalid_argument);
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
