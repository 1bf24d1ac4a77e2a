#pragma once
// FNV-1a, 64 bit: a fast, stable checksum of bytes (not cryptographic). Stable across
// runs, builds and machines of either byte order for byte data, so it can be stored: the
// IBL cache's key and payload checksum, the budget's offline-image hashes.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace parallax {

constexpr uint64_t kFnv1aOffsetBasis = 14695981039346656037ull;

inline uint64_t fnv1a(const void* data, size_t bytes, uint64_t hash = kFnv1aOffsetBasis) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < bytes; ++i) hash = (hash ^ p[i]) * 1099511628211ull;
    return hash;
}
inline uint64_t fnv1a(std::string_view s, uint64_t hash) { return fnv1a(s.data(), s.size(), hash); }

}  // namespace parallax
