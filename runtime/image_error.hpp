#pragma once
// How far a rendered HDR image is from a reference rendering of the same view: the error
// half of `parallax tradeoff` (docs/performance.md, "Speed and accuracy"). Images are
// linear RGBA floats as StereoRenderer::read_back() returns them; alpha is ignored.
#include <cstddef>
#include <span>

namespace parallax {

// PSNR's peak: display white. composite clamps the HDR image to [0, 1] before sRGB
// encoding, so 1 is the largest value a viewer can see; brighter HDR values still count
// in the RMSE (they are what exposure or bloom would reveal).
inline constexpr double kPsnrPeak = 1.0;
// A pixel's error is visible when its luminance differs from the reference's by more than
// 2% (Weber's law: about one just-noticeable difference at photopic levels). Below 5% of
// display white the threshold stops shrinking (the eye's threshold is roughly constant
// in absolute terms there), so noise in near-black pixels does not count as visible.
inline constexpr double kVisibleRelativeError = 0.02;
inline constexpr double kVisibleLuminanceFloor = 0.05;

struct ImageError {
    double rmse = 0.0;              // over R, G and B of every pixel
    double psnr_db = 0.0;           // 20 log10(kPsnrPeak / rmse); +infinity when rmse is 0
    double visible_fraction = 0.0;  // share of pixels whose luminance error is visible
    size_t pixels = 0;
};

// Sums over several image pairs (both eyes), so the metrics cover all their pixels at once.
// Optionally weighted per pixel: the RMSE and the visible fraction then average with those
// weights (`parallax tradeoff`'s density-weighted error weighs each render pixel by the
// panel pixels the lens gives it, render/lens_density.hpp: the error as the panel shows
// it). Unweighted, every pixel weighs 1.
class ImageErrorAccumulator {
public:
    // Throws std::invalid_argument when the sizes differ, are not whole RGBA pixels, or
    // `weights` is neither empty nor one finite, non-negative value per pixel.
    void add(std::span<const float> reference, std::span<const float> test, std::span<const float> weights = {});
    ImageError result() const;

private:
    double squared_sum_ = 0.0;  // Σ w·d² over R, G, B
    double visible_ = 0.0;      // Σ w over the visible pixels
    double weight_ = 0.0;       // Σ w
    size_t pixels_ = 0;
};

// Rec. 709 / sRGB primaries.
double relative_luminance(const float* rgb);

}  // namespace parallax
