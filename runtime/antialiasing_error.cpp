#include "runtime/antialiasing_error.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "runtime/image_error.hpp"

namespace parallax {

std::vector<float> decode_srgb(std::span<const uint8_t> rgba8) {
    // One table for the 256 codes: the decode is on every pixel of every measured frame.
    float table[256];
    for (int c = 0; c < 256; ++c) {
        const double v = c / 255.0;
        table[c] = float(v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4));
    }
    std::vector<float> out(rgba8.size());
    for (size_t i = 0; i < rgba8.size(); ++i) out[i] = i % 4 == 3 ? float(rgba8[i] / 255.0) : table[rgba8[i]];
    return out;
}

std::vector<float> box_downsample(std::span<const float> rgba, uint32_t width, uint32_t height, uint32_t factor) {
    if (factor == 0 || width % factor || height % factor || rgba.size() != size_t(width) * height * 4)
        throw std::invalid_argument("box_downsample: the image is not whole blocks of the factor");
    const uint32_t w = width / factor, h = height / factor;
    std::vector<float> out(size_t(w) * h * 4, 0.0f);
    const float norm = 1.0f / float(factor * factor);
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const float* in = &rgba[(size_t(y) * width + x) * 4];
            float* o = &out[(size_t(y / factor) * w + x / factor) * 4];
            for (int c = 0; c < 4; ++c) o[c] += in[c] * norm;
        }
    return out;
}

std::vector<float> silhouette_mask(std::span<const float> depth, uint32_t width, uint32_t height, uint32_t factor) {
    if (factor == 0 || width % factor || height % factor || depth.size() != size_t(width) * height)
        throw std::invalid_argument("silhouette_mask: the depth image is not whole blocks of the factor");
    const uint32_t w = width / factor, h = height / factor;
    std::vector<float> mask(size_t(w) * h, 0.0f);
    for (uint32_t by = 0; by < h; ++by)
        for (uint32_t bx = 0; bx < w; ++bx) {
            // Reverse-Z: distance ∝ 1/d, so the distance ratio far/near is d_max / d_min.
            float lo = INFINITY, hi = 0.0f;
            for (uint32_t y = by * factor; y <= std::min(height - 1, (by + 1) * factor); ++y)
                for (uint32_t x = bx * factor; x <= std::min(width - 1, (bx + 1) * factor); ++x) {
                    const float d = std::max(depth[size_t(y) * width + x], 0.0f);
                    lo = std::min(lo, d);
                    hi = std::max(hi, d);
                }
            // Sky (d = 0) beside geometry is an edge; sky beside sky is not.
            const bool edge = lo <= 0.0f ? hi > 0.0f : double(hi) > double(lo) * (1.0 + kSilhouetteDistanceStep);
            mask[size_t(by) * w + bx] = edge ? 1.0f : 0.0f;
        }
    return mask;
}

void ShimmerAccumulator::add(std::span<const float> reference_before, std::span<const float> reference_after,
                             std::span<const float> test_before, std::span<const float> test_after) {
    const size_t n = reference_before.size();
    if (n % 4 || reference_after.size() != n || test_before.size() != n || test_after.size() != n)
        throw std::invalid_argument("ShimmerAccumulator: the four frames must be RGBA images of one size");
    for (size_t i = 0; i < n; i += 4) {
        ++pixels_;
        const double reference_change =
            std::abs(relative_luminance(&reference_after[i]) - relative_luminance(&reference_before[i]));
        if (!(reference_change < kStillLuminanceChange)) continue;
        ++still_;
        for (size_t c = 0; c < 3; ++c) {
            const double d = double(test_after[i + c]) - double(test_before[i + c]);
            squared_sum_ += d * d;
        }
    }
}

double ShimmerAccumulator::rms() const { return still_ ? std::sqrt(squared_sum_ / (3.0 * double(still_))) : 0.0; }
size_t ShimmerAccumulator::still_pixels() const { return still_; }
size_t ShimmerAccumulator::pixels() const { return pixels_; }

}  // namespace parallax
