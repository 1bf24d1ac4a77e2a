// 8-bit images: PNG output (stb_image_write) and PNG/JPEG decoding (stb_image) for glTF
// textures and for reading rendered images back in tests.
#include <stb_image.h>
#include <stb_image_write.h>

#include <cstring>
#include <memory>

#include "base/file_bytes.hpp"
#include "base/atomic_file.hpp"
#include "render/image/image_io.hpp"
#include "render/image/image_limits.hpp"

namespace parallax {

void write_png_rgba8(const std::filesystem::path& file, uint32_t width, uint32_t height,
                     const uint8_t* rgba) {
    check_image_size(width, height, file.string());
    write_atomically(file, [&](const std::filesystem::path& tmp) {
        return stbi_write_png(tmp.c_str(), int(width), int(height), 4, rgba, int(width * 4)) != 0;
    });
}

namespace {

// glTF textures are image/png or image/jpeg (glTF 2.0, "Images"). stb_image decodes more
// (PNM, PSD, GIF, TGA, ...) and Debian's libstb reads past the end of some of those (a
// fuzzed 16-bit PGM: tests/fuzz/regressions/texture_pgm_16bit_overread.pgm), so only the
// two allowed signatures reach it.
bool is_png_or_jpeg(const uint8_t* bytes, size_t size) {
    static constexpr uint8_t kPng[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    static constexpr uint8_t kJpeg[3] = {0xFF, 0xD8, 0xFF};
    return (size >= sizeof kPng && std::memcmp(bytes, kPng, sizeof kPng) == 0) ||
           (size >= sizeof kJpeg && std::memcmp(bytes, kJpeg, sizeof kJpeg) == 0);
}

}  // namespace

TextureImage decode_image_rgba8(const uint8_t* bytes, size_t size, const std::string& source) {
    if (size == 0 || size > kMaxImageFileBytes) throw InputError(source + ": empty or oversized image data");
    if (!is_png_or_jpeg(bytes, size)) throw InputError(source + ": not a PNG or JPEG image (the only image types glTF allows)");
    int width = 0, height = 0, channels = 0;
    // The header alone first: the size check must come before stb allocates the pixels.
    if (!stbi_info_from_memory(bytes, int(size), &width, &height, &channels)) {
        throw InputError(source + ": cannot decode image: " + stbi_failure_reason());
    }
    check_image_size(width, height, source);
    check_image_data_size(width, height, size, kMaxTexturePixelsPerByte, source);
    std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
        stbi_load_from_memory(bytes, int(size), &width, &height, &channels, 4), stbi_image_free);
    if (!pixels) throw InputError(source + ": cannot decode image: " + stbi_failure_reason());
    TextureImage image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    image.rgba8.resize(size_t(width) * size_t(height) * 4);
    std::memcpy(image.rgba8.data(), pixels.get(), image.rgba8.size());
    return image;
}

TextureImage load_image_rgba8(const std::filesystem::path& file) {
    const auto bytes = read_file_bytes(file, kMaxImageFileBytes, file.string());
    return decode_image_rgba8(bytes.data(), bytes.size(), file.string());
}

}  // namespace parallax
