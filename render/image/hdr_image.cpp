// Environment maps in: OpenEXR or Radiance .hdr, recognised by their magic bytes (not the
// extension, which damaged or renamed files do not have), then sanitised.
#include <stb_image.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <memory>

#include "render/common/file_bytes.hpp"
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

HdrImage load_radiance(const std::filesystem::path& file, const std::string& source) {
    const auto bytes = read_file_bytes(file, kMaxImageFileBytes, source);
    int width = 0, height = 0, channels = 0;
    if (!stbi_info_from_memory(bytes.data(), int(bytes.size()), &width, &height, &channels)) {
        throw InputError(source + ": cannot read Radiance image: " + stbi_failure_reason());
    }
    check_image_size(width, height, source);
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
