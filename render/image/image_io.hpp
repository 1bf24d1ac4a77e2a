#pragma once
// Image files in and out. Writers are atomic: they write "<file>.tmp" and rename, so a
// failure never leaves a half-written image. Readers throw InputError naming the file.
#include <cstdint>
#include <cstddef>
#include <filesystem>
#include <string>

#include "render/scene/scene.hpp"

namespace parallax {

// 8-bit RGBA rows top to bottom, already encoded (sRGB).
void write_png_rgba8(const std::filesystem::path& file, uint32_t width, uint32_t height,
                     const uint8_t* rgba);
// Linear float RGBA rows top to bottom; stored as RGB half or float (docs/formats.md).
void write_exr_rgb(const std::filesystem::path& file, uint32_t width, uint32_t height,
                   const float* rgba);
// Linear float RGBA of an OpenEXR or Radiance .hdr file, sanitised: NaN -> 0, +Inf and
// values above 65504 clamped, negatives -> 0 (docs/formats.md says why). An OpenEXR file's
// `envmap` attribute sets the layout (cube: N x 6N, else refused); everything else is lat-long.
HdrImage load_hdr_image(const std::filesystem::path& file);
// Any image for tests (EXR read back): unsanitised float RGBA.
HdrImage read_exr_raw(const std::filesystem::path& file);

// Makes an HDR image safe to sample: NaN -> 0, negative -> 0, +Inf and values above
// 65504 (the largest half float) -> 65504; alpha NaN -> 1, alpha clamped to [0, 1].
void sanitize_hdr(HdrImage& image);

// PNG or JPEG (anything stb_image decodes) to 8-bit RGBA, rows top to bottom. `source`
// names the image in error messages. Images over the size limit are rejected before
// decoding (docs/formats.md).
TextureImage decode_image_rgba8(const uint8_t* bytes, size_t size, const std::string& source);
TextureImage load_image_rgba8(const std::filesystem::path& file);

}  // namespace parallax
