// The lens density map (render/lens_density.hpp) against the radial map it is derived
// from, and its PNG (runtime/lens_density_plot.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "render/lens_density.hpp"
#include "render/lens_mesh.hpp"
#include "runtime/lens_density_plot.hpp"

namespace parallax {
namespace {

HmdProfile symmetric_hmd(float k1, float k2, float chroma_g = 1.0f) {
    HmdProfile hmd = resolve_hmd("vive-90");
    for (EyeFov& f : hmd.fov) f = EyeFov{-0.9f, 0.9f, 0.9f, -0.9f};
    hmd.distortion = LensDistortion{k1, k2, {1.0f, chroma_g, 1.0f}};
    return hmd;
}

TEST(LensDensity, IsConstantWithoutDistortionAndScalesWithTheSquareOfTheRenderScale) {
    const HmdProfile hmd = symmetric_hmd(0.0f, 0.0f);
    for (double scale : {1.0, 0.5}) {
        const LensDensityMap m = lens_density_map(hmd, 0, 64, 72, scale);
        EXPECT_DOUBLE_EQ(m.shown_fraction, 1.0);
        for (float d : m.density) ASSERT_NEAR(d, 1.0 / (scale * scale), 1e-6) << scale;
    }
}

TEST(LensDensity, FallsMonotonicallyFromTheCentreWithPositiveK1) {
    const HmdProfile hmd = symmetric_hmd(0.22f, 0.24f, 1.02f);
    const uint32_t n = 101;  // odd: the middle sample is the optical axis
    const LensDensityMap m = lens_density_map(hmd, 0, n, n);
    const uint32_t mid = n / 2;
    EXPECT_NEAR(m.density[mid * n + mid], 1.0 / (1.02 * 1.02), 1e-6);  // 1/chroma² on the axis
    for (uint32_t x = mid + 1; x < n; ++x) {
        EXPECT_LT(m.density[mid * n + x], m.density[mid * n + x - 1]) << x;      // rightward
        EXPECT_LT(m.density[mid * n + n - 1 - x], m.density[mid * n + n - x]) << x;  // leftward
        EXPECT_LT(m.density[x * n + mid], m.density[(x - 1) * n + mid]) << x;    // downward
    }
    EXPECT_LT(m.min_shown, 0.5f);  // the corners get well under one panel pixel each
}

// The closed form 1/(c² g h') against the numerical Jacobian of lens_source itself, and
// the inverse against the forward map: a wrong factor in either formula fails here.
TEST(LensDensity, EqualsTheInverseJacobianDeterminantOfTheLensMap) {
    const LensDistortion lens{0.22f, 0.24f, {0.99f, 1.02f, 1.05f}};
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int i = 0; i < 200; ++i) {
        const glm::dvec2 t{u(rng), u(rng)};
        const double h = 1e-6;
        const glm::dvec2 dx = (lens_source(lens, t + glm::dvec2(h, 0), 1) - lens_source(lens, t - glm::dvec2(h, 0), 1)) / (2 * h);
        const glm::dvec2 dy = (lens_source(lens, t + glm::dvec2(0, h), 1) - lens_source(lens, t - glm::dvec2(0, h), 1)) / (2 * h);
        const double det = dx.x * dy.y - dx.y * dy.x;
        EXPECT_NEAR(lens_density_at_panel(lens, t), 1.0 / det, 1e-6 / det) << t.x << "," << t.y;
        glm::dvec2 back;
        ASSERT_TRUE(panel_point_of(lens, lens_source(lens, t, 1), back));
        EXPECT_NEAR(back.x, t.x, 1e-9);
        EXPECT_NEAR(back.y, t.y, 1e-9);
    }
}

TEST(LensDensity, NothingBeyondTheFoldOfANegativeLensIsShown) {
    // h(ρ) = ρ − 0.3 ρ³ peaks at ρ = 1/√0.9 ≈ 1.054 with h ≈ 0.703: eye-image points
    // farther out than that have no panel point inside the lens; those whose panel point
    // lies beyond the panel's edge (|t| > 0.9 on the axes, h(0.9) = 0.681) are not shown
    // either: about a quarter of the eye image is.
    const HmdProfile hmd = symmetric_hmd(-0.3f, 0.0f);
    const LensDensityMap m = lens_density_map(hmd, 0, 90, 90);
    EXPECT_LT(m.shown_fraction, 1.0);
    EXPECT_GT(m.shown_fraction, 0.2);
    glm::dvec2 t;
    EXPECT_FALSE(panel_point_of(hmd.distortion, {0.75, 0.0}, t));
    EXPECT_TRUE(panel_point_of(hmd.distortion, {0.65, 0.0}, t));
    EXPECT_EQ(m.density[0], 0.0f);  // the corner, |s| = 1.27
}

TEST(LensDensityPlot, HasItsTitleBothMapsAndTheColourBarInked) {
    const LensDensityPlot plot = draw_lens_density_plot(resolve_hmd("vive-90"), 1.0, 120);
    EXPECT_GT(inked_pixels(plot.image, plot.title), 200u);
    for (const PlotRect& eye : plot.eyes) {
        const size_t area = size_t(eye.right - eye.left + 1) * size_t(eye.bottom - eye.top + 1);
        EXPECT_EQ(inked_pixels(plot.image, eye), area);  // every sample coloured (or grey)
    }
    EXPECT_GT(inked_pixels(plot.image, plot.colour_bar), 0u);
    EXPECT_LT(plot.title.right, plot.image.width);  // not clipped, even with narrow maps
}

}  // namespace
}  // namespace parallax
