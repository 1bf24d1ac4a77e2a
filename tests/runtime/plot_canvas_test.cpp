// The plot canvas's text, ticks and legend: what every PNG plot's labels are drawn with.
#include <gtest/gtest.h>

#include "runtime/frame/plot_canvas.hpp"

namespace parallax {
namespace {

TEST(PlotCanvas, TextInksOnlyItsOwnBox) {
    RgbaImage image = blank_plot_image(200, 60);
    Canvas canvas{image};
    const int w = canvas.text(10, 20, "Frame time", kPlotAxis, 2);
    EXPECT_EQ(w, text_width("Frame time", 2));
    EXPECT_GT(inked_pixels(image, {10, 20, 10 + w, 20 + text_height(2) + 4}), 60u);
    EXPECT_EQ(inked_pixels(image, {0, 0, 199, 59}), inked_pixels(image, {10, 20, 10 + w, 20 + text_height(2) + 4}));
}

TEST(PlotCanvas, VerticalTextRunsUpwardFromItsStart) {
    RgbaImage image = blank_plot_image(60, 200);
    Canvas canvas{image};
    const int length = draw_text_vertical(canvas, 20, 150, "ms", kPlotAxis, 2);
    ASSERT_GT(length, 0);
    const PlotRect column{20, 150 - length, 20 + text_height(2) + 4, 150};
    EXPECT_GT(inked_pixels(image, column), 20u);
    EXPECT_EQ(inked_pixels(image, {0, 0, 59, 199}), inked_pixels(image, column));
    // Upright text of the same string would be wider than tall; this is taller than wide.
    EXPECT_GT(length, text_height(2));
}

TEST(PlotCanvas, TicksCoverTheRangeOnA125Step) {
    const PlotTicks ms = PlotTicks::around(0.0, 23.0);
    EXPECT_DOUBLE_EQ(ms.step, 5.0);
    EXPECT_DOUBLE_EQ(ms.lo, 0.0);
    EXPECT_DOUBLE_EQ(ms.hi, 25.0);
    EXPECT_EQ(ms.values().size(), 6u);
    EXPECT_EQ(ms.label(15.0), "15");
    const PlotTicks scale = PlotTicks::around(0.0, 1.0, 5);
    EXPECT_DOUBLE_EQ(scale.step, 0.2);
    EXPECT_EQ(scale.values().size(), 6u);
    EXPECT_EQ(scale.label(0.4), "0.4");
    EXPECT_EQ(scale.label(0.0), "0.0");
    EXPECT_EQ(PlotTicks::around(0.0, 0.1, 4).label(0.025), "0.03") << "a 0.05 step needs two decimals";
    const PlotTicks flat = PlotTicks::around(3.0, 3.0);  // one value still gets an axis
    EXPECT_LT(flat.lo, 3.0);
    EXPECT_GT(flat.hi, 3.0);
}

TEST(PlotCanvas, LegendDrawsEverySwatchAndLabel) {
    RgbaImage image = blank_plot_image(300, 100);
    Canvas canvas{image};
    const PlotColor red{210, 40, 40, 255};
    const PlotRect box = draw_legend(canvas, 290, 10, {{"refresh period", red, LegendMark::dashed}, {"missed frame", red, LegendMark::tick}}, 1);
    EXPECT_EQ(box.right, 290);
    EXPECT_LT(box.left, 290 - text_width("refresh period"));
    const int row = (box.bottom - box.top) / 2;
    EXPECT_GT(inked_pixels(image, {box.left + 1, box.top + 1, box.right - 1, box.top + row}), 30u);
    EXPECT_GT(inked_pixels(image, {box.left + 1, box.top + row, box.right - 1, box.bottom - 1}), 30u);
}

}  // namespace
}  // namespace parallax
