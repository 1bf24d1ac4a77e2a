#include "render/ibl/ibl_cache.hpp"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <system_error>

#include "base/atomic_file.hpp"
#include "shaders/ibl_brdf_lut.comp.spv.h"
#include "shaders/ibl_downsample.comp.spv.h"
#include "shaders/ibl_equirect_to_cube.comp.spv.h"
#include "shaders/ibl_irradiance.comp.spv.h"
#include "shaders/ibl_prefilter.comp.spv.h"

namespace parallax::ibl {
namespace {

constexpr char kMagic[8] = {'P', 'X', 'I', 'B', 'L', '0', '0', '2'};

struct Header {
    char magic[8];
    uint64_t key;
    uint32_t irradiance_size, prefilter_size, prefilter_levels, reserved;
    uint64_t irradiance_bytes, prefiltered_bytes, phong_bytes;
    uint64_t checksum;  // of every payload
};

uint64_t payload_checksum(const CachedMaps& maps) {
    const uint64_t h = fnv1a(maps.irradiance.data(), maps.irradiance.size());
    return fnv1a(maps.phong.data(), maps.phong.size(), fnv1a(maps.prefiltered.data(), maps.prefiltered.size(), h));
}

}  // namespace

uint64_t spirv_hash(std::span<const std::span<const uint32_t>> kernels) {
    uint64_t h = fnv1a(std::string_view("parallax-ibl-kernels"), kFnv1aOffsetBasis);
    for (std::span<const uint32_t> words : kernels) {
        const uint64_t count = words.size();  // so that moving a word across kernels changes it
        h = fnv1a(&count, sizeof(count), h);
        h = fnv1a(words.data(), words.size_bytes(), h);
    }
    return h;
}

uint64_t kernels_hash() {
    const std::span<const uint32_t> kernels[] = {ibl_equirect_to_cube_comp_spv, ibl_downsample_comp_spv,
                                                 ibl_irradiance_comp_spv, ibl_prefilter_comp_spv,
                                                 ibl_brdf_lut_comp_spv};
    return spirv_hash(kernels);
}

std::filesystem::path default_cache_dir() {
    if (const char* dir = std::getenv("PARALLAX_CACHE_DIR"); dir && *dir) return std::filesystem::path(dir) / "ibl";
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "parallax" / "ibl";
    if (const char* home = std::getenv("HOME"); home && *home)
        return std::filesystem::path(home) / ".cache" / "parallax" / "ibl";
    return {};
}

std::filesystem::path cache_file(const std::filesystem::path& dir, uint64_t key) {
    char name[32];
    std::snprintf(name, sizeof(name), "%016llx.pxibl", static_cast<unsigned long long>(key));
    return dir / name;
}

std::optional<CachedMaps> read_cache(const std::filesystem::path& file, uint64_t key) {
    std::ifstream in(file, std::ios::binary);
    if (!in) return std::nullopt;
    Header h{};
    if (!in.read(reinterpret_cast<char*>(&h), sizeof(h))) return std::nullopt;
    if (std::memcmp(h.magic, kMagic, sizeof(kMagic)) != 0 || h.key != key) return std::nullopt;
    // Sizes come from the file: bound them before allocating (a 4096² face chain is < 1 GiB).
    if (h.irradiance_bytes > (1ull << 30) || h.prefiltered_bytes > (1ull << 30) || h.phong_bytes > (1ull << 30))
        return std::nullopt;
    CachedMaps maps;
    maps.irradiance_size = h.irradiance_size;
    maps.prefilter_size = h.prefilter_size;
    maps.prefilter_levels = h.prefilter_levels;
    maps.irradiance.resize(h.irradiance_bytes);
    maps.prefiltered.resize(h.prefiltered_bytes);
    maps.phong.resize(h.phong_bytes);
    for (std::vector<uint8_t>* payload : {&maps.irradiance, &maps.prefiltered, &maps.phong})
        if (!in.read(reinterpret_cast<char*>(payload->data()), std::streamsize(payload->size()))) return std::nullopt;
    if (in.peek() != std::ifstream::traits_type::eof()) return std::nullopt;  // trailing bytes: not ours
    if (payload_checksum(maps) != h.checksum) return std::nullopt;
    return maps;
}

bool write_cache(const std::filesystem::path& file, uint64_t key, const CachedMaps& maps) {
    Header h{};
    std::memcpy(h.magic, kMagic, sizeof(kMagic));
    h.key = key;
    h.irradiance_size = maps.irradiance_size;
    h.prefilter_size = maps.prefilter_size;
    h.prefilter_levels = maps.prefilter_levels;
    h.irradiance_bytes = maps.irradiance.size();
    h.prefiltered_bytes = maps.prefiltered.size();
    h.phong_bytes = maps.phong.size();
    h.checksum = payload_checksum(maps);
    std::string bytes(reinterpret_cast<const char*>(&h), sizeof(h));
    bytes.append(reinterpret_cast<const char*>(maps.irradiance.data()), maps.irradiance.size());
    bytes.append(reinterpret_cast<const char*>(maps.prefiltered.data()), maps.prefiltered.size());
    bytes.append(reinterpret_cast<const char*>(maps.phong.data()), maps.phong.size());
    try {
        std::error_code ec;
        std::filesystem::create_directories(file.parent_path(), ec);
        write_file_atomic(file, bytes);
        return true;
    } catch (const std::exception&) {
        return false;  // a read-only or full cache must not fail a render
    }
}

}  // namespace parallax::ibl
