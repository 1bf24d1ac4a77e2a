// Environment maps in: OpenEXR or Radiance .hdr, recognised by their magic bytes (not the
// extension, which damaged or renamed files do not have), then sanitised.
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include "base/file_bytes.hpp"
#include "render/image/exr_reader.hpp"
#include "render/image/image_io.hpp"
#include "render/image/image_limits.hpp"

namespace parallax {
namespace {

// The largest finite half float: keeps values representable if the renderer uploads the
// map as R16G16B16A16_SFLOAT, and bounds the energy a single texel can inject.
constexpr float kMaxRadiance = 65504.0f;

enum class HdrFormat { OpenExr, Radiance, Unknown };

HdrFormat sniff(const std::filesystem::path& file, const std::string& source) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(source + ": file not found");
    char head[10] = {};
    std::ifstream in(file, std::ios::binary);
    in.read(head, sizeof head);
    const auto got = in.gcount();
    if (got >= 4 && std::memcmp(head, "\x76\x2f\x31\x01", 4) == 0) return HdrFormat::OpenExr;
    if (got >= 2 && head[0] == '#' && head[1] == '?') return HdrFormat::Radiance;
    return HdrFormat::Unknown;
}

// Offset of the first pixel byte: after the identifier line, the header lines up to the
// first empty one, and the resolution line (stb_image's reading of the header).
size_t radiance_pixel_offset(const std::vector<uint8_t>& bytes) {
    size_t pos = 0;
    auto next_line = [&] {
        const size_t begin = pos;
        while (pos < bytes.size() && bytes[pos] != '\n') ++pos;
        const size_t length = pos - begin;
        if (pos < bytes.size()) ++pos;
        return length;
    };
    next_line();                   // "#?RADIANCE"
    while (next_line() != 0 && pos < bytes.size()) {}
    next_line();                   // "-Y <height> +X <width>"
    return pos;
}

// Debian's stb_image (2.27) loops forever on a run or dump of length 0 inside an RLE
// scanline, and a truncated file reads as zeros past its end, so a cut-off download hangs
// the loader. The pixel stream is walked here first, the way stb will walk it, and refused
// unless every scanline is complete and every run has a length.
void check_radiance_pixels(const std::vector<uint8_t>& bytes, int width, int height, const std::string& source) {
    size_t pos = radiance_pixel_offset(bytes);
    const auto fail = [&](const std::string& problem) {
        throw InputError(source + ": cannot read Radiance image: " + problem + " at byte " + std::to_string(pos));
    };
    const auto need = [&](uint64_t n) {
        if (bytes.size() - pos < n) fail("file ends inside the pixel data (truncated)");
    };
    const uint64_t flat_bytes = uint64_t(width) * uint64_t(height) * 4;
    if (width < 8 || width >= 32768) return need(flat_bytes);  // stb reads these flat
    for (int y = 0; y < height; ++y) {
        need(4);
        if (bytes[pos] != 2 || bytes[pos + 1] != 2 || (bytes[pos + 2] & 0x80)) {
            // Not RLE: stb decodes the whole image flat from here, starting over at pixel 0.
            return need(flat_bytes);
        }
        if (((bytes[pos + 2] << 8) | bytes[pos + 3]) != width) fail("scanline length differs from the image width");
        pos += 4;
        for (int component = 0; component < 4; ++component) {
            for (int x = 0; x < width;) {
                need(1);
                const bool run = bytes[pos] > 128;
                const int count = run ? bytes[pos] - 128 : bytes[pos];
                if (count == 0) fail("run of length 0 in an RLE scanline");
                if (count > width - x) fail("RLE run past the end of its scanline");
                need(1 + (run ? 1 : uint64_t(count)));
                pos += 1 + (run ? 1 : size_t(count));
                x += count;
            }
        }
    }
}

HdrImage load_radiance(const std::filesystem::path& file, const std::string& source) {
    const auto bytes = read_file_bytes(file, kMaxImageFileBytes, source);
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels)) {
        throw InputError(source + ": cannot read Radiance image: " + stbi_failure_reason());
    }
    check_image_size(width, height, source);
    check_image_data_size(width, height, bytes.size(), kMaxRadiancePixelsPerByte, source);
    check_radiance_pixels(bytes, width, height, source);
    std::unique_ptr<float, void (*)(void*)> pixels(
        stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels, 4),
        stbi_image_free);
    if (!pixels) throw InputError(source + ": cannot read Radiance image: " + stbi_failure_reason());
    HdrImage image;
    image.width = uint32_t(width);
    image.height = uint32_t(height);
    image.rgba.assign(pixels.get(), pixels.get() + size_t(width) * size_t(height) * 4);
    return image;
}

float sanitize_radiance(float v) {
    if (std::isnan(v) || v <= 0.0f) return 0.0f;  // also maps -Inf and -0 to +0
    return std::min(v, kMaxRadiance);
}

float sanitize_alpha(float a) { return std::isnan(a) ? 1.0f : std::clamp(a, 0.0f, 1.0f); }

}  // namespace

void sanitize_hdr(HdrImage& image) {
    for (size_t i = 0; i + 3 < image.rgba.size(); i += 4) {
        for (size_t c = 0; c < 3; ++c) image.rgba[i + c] = sanitize_radiance(image.rgba[i + c]);
        image.rgba[i + 3] = sanitize_alpha(image.rgba[i + 3]);
    }
}

HdrImage read_exr_raw(const std::filesystem::path& file) {
    return read_exr_first_part(file, file.string());
}

HdrImage load_hdr_image(const std::filesystem::path& file) {
    const std::string source = file.string();
    HdrImage image;
    switch (sniff(file, source)) {
        case HdrFormat::OpenExr: image = read_exr_first_part(file, source); break;
        case HdrFormat::Radiance: image = load_radiance(file, source); break;
        case HdrFormat::Unknown:
            throw InputError(source + ": not an OpenEXR or Radiance .hdr image");
    }
    sanitize_hdr(image);
    return image;
}

}  // namespace parallax
