#pragma once
// Size limits for decoded images. A corrupt or hostile header can claim any size; these
// bound the allocation before any pixel is decoded. 16384 is the largest image dimension
// Vulkan implementations commonly support; 2^26 pixels (8192 x 8192) is 256 MiB as RGBA8
// and 1 GiB as float RGBA, the most one asset may cost.
#include <cstdint>
#include <string>

#include "base/input_error.hpp"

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

// A header can claim far more pixels than its file could encode; allocating for the claim
// before decoding would let a 100-byte file take a gigabyte (a memory bomb). Each format's
// best compression bounds how many pixels one byte of file can hold:
//   Radiance .hdr: new-style RLE, 2 bytes per run of up to 127 values of one of 4 components
//                  -> 16 pixels per byte; limit 32;
//   OpenEXR:       zlib (at most ~1032:1) over at least one 2-byte half channel -> ~516; PIZ's
//                  Huffman run codes less; limit 1024 (a perfectly flat DWA-compressed map
//                  could compress further and is refused: no lighting input looks like that);
//   PNG / JPEG:    zlib over 1-bit palette rows -> ~8256; JPEG's flat blocks far less; limit 16384.
constexpr int64_t kMaxRadiancePixelsPerByte = 32;
constexpr int64_t kMaxExrPixelsPerByte = 1024;
constexpr int64_t kMaxTexturePixelsPerByte = 16384;

inline void check_image_data_size(int64_t width, int64_t height, uint64_t file_bytes,
                                  int64_t max_pixels_per_byte, const std::string& source) {
    const int64_t pixels = width * height;  // after check_image_size: at most 2^26
    if (uint64_t(pixels) > file_bytes * uint64_t(max_pixels_per_byte)) {
        throw InputError(source + ": header claims " + std::to_string(width) + "x" + std::to_string(height) +
                         " pixels, more than its " + std::to_string(file_bytes) +
                         " bytes can hold (truncated or corrupt)");
    }
}

}  // namespace parallax
