#include "runtime/image_error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace parallax {

double relative_luminance(const float* rgb) {
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}

void ImageErrorAccumulator::add(std::span<const float> reference, std::span<const float> test,
                                std::span<const float> weights) {
    if (reference.size() != test.size() || reference.size() % 4 != 0)
        throw std::invalid_argument("image error: the images differ in size or are not RGBA");
    if (!weights.empty() && weights.size() != reference.size() / 4)
        throw std::invalid_argument("image error: one weight per pixel expected");
    for (float w : weights)
        if (!(w >= 0.0f) || !std::isfinite(w)) throw std::invalid_argument("image error: weights must be finite and >= 0");
    for (size_t i = 0; i < reference.size(); i += 4) {
        const double w = weights.empty() ? 1.0 : double(weights[i / 4]);
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(test[i + c]) - double(reference[i + c]);
            squared_sum_ += w * d * d;
        }
        const double y_ref = relative_luminance(&reference[i]);
        const double dy = std::abs(relative_luminance(&test[i]) - y_ref);
        if (dy > kVisibleRelativeError * std::max(y_ref, kVisibleLuminanceFloor)) visible_ += w;
        weight_ += w;
    }
    pixels_ += reference.size() / 4;
}

ImageError ImageErrorAccumulator::result() const {
    ImageError e;
    e.pixels = pixels_;
    if (!(weight_ > 0.0)) return e;  // no pixels, or none that counts
    e.rmse = std::sqrt(squared_sum_ / (3.0 * weight_));
    e.psnr_db = e.rmse > 0.0 ? 20.0 * std::log10(kPsnrPeak / e.rmse) : std::numeric_limits<double>::infinity();
    e.visible_fraction = visible_ / weight_;
    return e;
}

}  // namespace parallax
