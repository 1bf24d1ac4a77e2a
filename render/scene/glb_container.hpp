#pragma once
// The GLB binary container, checked strictly before any JSON is parsed (glTF 2.0 spec,
// section "Binary glTF Layout"): a 12-byte header, a JSON chunk first, at most one BIN
// chunk right after it, 4-byte aligned chunk lengths, total length matching the file.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace parallax {

struct GlbContents {
    std::string json;                           // the JSON chunk, without trailing padding
    std::optional<std::vector<uint8_t>> bin;    // the BIN chunk, padding included
};

// Throws InputError("<source>: GLB: <problem>").
GlbContents parse_glb(const std::vector<uint8_t>& file, const std::string& source);

bool looks_like_glb(const std::vector<uint8_t>& file);

}  // namespace parallax
