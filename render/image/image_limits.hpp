#pragma once
// Size limits for decoded images. A corrupt or hostile header can claim any size; these
// bound the allocation before any pixel is decoded. 16384 is the largest image dimension
// Vulkan implementations commonly support; 2^26 pixels (8192 x 8192) is 256 MiB as RGBA8
// and 1 GiB as float RGBA, the most one asset may cost.
#include <cstdint>
#include <string>

#include "runtime/input_error.hpp"

namespace parallax {

constexpr int64_t kMaxImageSide = 16384;
constexpr int64_t kMaxImagePixels = int64_t(1) << 26;
constexpr uint64_t kMaxImageFileBytes = uint64_t(1) << 30;

inline void check_image_size(int64_t width, int64_t height, const std::string& source) {
    if (width <= 0 || height <= 0) {
        throw InputError(source + ": empty image (" + std::to_string(width) + "x" +
                         std::to_string(height) + ")");
    }
    if (width > kMaxImageSide || height > kMaxImageSide || width * height > kMaxImagePixels) {
        throw InputError(source + ": image too large (" + std::to_string(width) + "x" +
                         std::to_string(height) + ", limit " + std::to_string(kMaxImageSide) +
                         " per side and " + std::to_string(kMaxImagePixels) + " pixels)");
    }
}

}  // namespace parallax
