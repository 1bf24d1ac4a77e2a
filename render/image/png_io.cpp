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

uint32_t read_be32(const uint8_t* p) {
    return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | uint32_t(p[3]);
}

// A PNG is a signature and chunks of length (4 bytes, big-endian), type (4), data, CRC (4),
// up to IEND. Debian's libstb grows its IDAT buffer to a chunk's *claimed* length before it
// reads the data: a 129-byte image whose IDAT claimed 1.46 GB (fuzz find,
// tests/fuzz/regressions/gltf_png_chunk_length_bomb.glb) made it allocate that. Every
// chunk must therefore fit in the bytes there are, and IEND must come, before stb sees it.
void check_png_chunks(const uint8_t* bytes, size_t size, const std::string& source) {
    size_t at = 8;  // after the signature
    while (true) {
        if (size - at < 12) throw InputError(source + ": PNG ends at byte " + std::to_string(size) + " before its IEND chunk");
        const uint32_t length = read_be32(bytes + at);
        const std::string type(reinterpret_cast<const char*>(bytes + at + 4), 4);
        if (length > size - at - 12) {
            throw InputError(source + ": PNG chunk at byte " + std::to_string(at) + " claims " + std::to_string(length) +
                             " bytes, the image has " + std::to_string(size - at - 12) + " after its header");
        }
        at += 12 + size_t(length);
        if (type == "IEND") return;
    }
}

bool is_png(const uint8_t* bytes, size_t size) { return size >= 8 && bytes[0] == 0x89 && bytes[1] == 'P'; }

}  // namespace

TextureImage decode_image_rgba8(const uint8_t* bytes, size_t size, const std::string& source) {
    if (size == 0 || size > kMaxImageFileBytes) throw InputError(source + ": empty or oversized image data");
    if (!is_png_or_jpeg(bytes, size)) throw InputError(source + ": not a PNG or JPEG image (the only image types glTF allows)");
    if (is_png(bytes, size)) check_png_chunks(bytes, size, source);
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
