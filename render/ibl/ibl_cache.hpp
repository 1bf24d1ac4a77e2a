#pragma once
// The on-disk cache of pre-convolved environments: one file per environment, named by a
// 64-bit content key (the environment's radiance data and parameters plus the build
// settings), holding the irradiance cube and the pre-filtered mip chains as the GPU's raw
// RGBA16F texels. A file that is missing, truncated, of another version or key, or whose
// payload checksum does not match, is simply not a hit: the caller rebuilds and rewrites it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "base/fnv1a.hpp"

namespace parallax::ibl {

// The cache key and the payload checksum (a collision only costs a wrong-looking
// environment, and the key also covers sizes and settings).
using parallax::fnv1a;

struct CachedMaps {
    uint32_t irradiance_size = 0;
    uint32_t prefilter_size = 0;
    uint32_t prefilter_levels = 0;
    std::vector<uint8_t> irradiance;   // 6 faces, RGBA16F, face-major then rows
    std::vector<uint8_t> prefiltered;  // every mip in order, each 6 faces
    std::vector<uint8_t> phong;        // the Phong chain, the same way; empty when not built
};

// The kernels' output is what an entry holds, so the key covers their code: the hash of
// each IBL kernel's SPIR-V (the embedded *_comp_spv arrays), in a fixed order. A rebuilt
// kernel that compiles to other words gets other keys; old entries are never hit again.
uint64_t spirv_hash(std::span<const std::span<const uint32_t>> kernels);
// spirv_hash() of the five kernels environment_lighting.cpp dispatches.
uint64_t kernels_hash();

// Where entries live: $PARALLAX_CACHE_DIR/ibl when that is set (tests point it at a fresh
// folder; docs/formats.md), else $XDG_CACHE_HOME/parallax/ibl, else
// $HOME/.cache/parallax/ibl, else empty (no caching).
std::filesystem::path default_cache_dir();
std::filesystem::path cache_file(const std::filesystem::path& dir, uint64_t key);

std::optional<CachedMaps> read_cache(const std::filesystem::path& file, uint64_t key);
// Writes atomically (base/atomic_file.hpp); false (and nothing left behind) on failure.
bool write_cache(const std::filesystem::path& file, uint64_t key, const CachedMaps& maps);

}  // namespace parallax::ibl
