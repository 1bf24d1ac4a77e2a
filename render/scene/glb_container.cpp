#include "render/scene/glb_container.hpp"

#include <cstring>

#include "base/input_error.hpp"

namespace parallax {
namespace {

constexpr uint32_t kMagic = 0x46546C67;      // "glTF"
constexpr uint32_t kJsonChunk = 0x4E4F534A;  // "JSON"
constexpr uint32_t kBinChunk = 0x004E4942;   // "BIN\0"

uint32_t read_u32(const std::vector<uint8_t>& bytes, size_t offset) {
    uint32_t v;
    std::memcpy(&v, bytes.data() + offset, 4);  // GLB is little-endian, as is every target we build for
    return v;
}

[[noreturn]] void fail(const std::string& source, const std::string& problem) {
    throw InputError(source + ": GLB: " + problem);
}

}  // namespace

bool looks_like_glb(const std::vector<uint8_t>& file) {
    return file.size() >= 4 && read_u32(file, 0) == kMagic;
}

GlbContents parse_glb(const std::vector<uint8_t>& file, const std::string& source) {
    if (file.size() < 12) fail(source, "file ends inside the 12-byte header");
    if (read_u32(file, 0) != kMagic) fail(source, "invalid magic (not a binary glTF file)");
    if (read_u32(file, 4) != 2) fail(source, "unsupported version " + std::to_string(read_u32(file, 4)) + " (expected 2)");
    const uint32_t length = read_u32(file, 8);
    if (length < 20) fail(source, "declared length " + std::to_string(length) + " is too small for a JSON chunk");
    if (length > file.size()) fail(source, "declared length " + std::to_string(length) + " exceeds file size " + std::to_string(file.size()));
    // Bytes after the declared length are ignored (the validator only warns about them).

    GlbContents out;
    bool have_json = false;
    size_t offset = 12;
    for (int index = 0; offset < length; ++index) {
        if (length - offset < 8) fail(source, "file ends inside a chunk header");
        const uint32_t chunk_length = read_u32(file, offset);
        const uint32_t type = read_u32(file, offset + 4);
        offset += 8;
        if (chunk_length > length - offset) fail(source, "chunk length exceeds file size");
        if (chunk_length % 4 != 0) fail(source, "chunk length " + std::to_string(chunk_length) + " is not a multiple of 4");
        if (index == 0 && type != kJsonChunk) fail(source, "first chunk is not JSON");
        if (type == kJsonChunk) {
            if (have_json) fail(source, "duplicate JSON chunk");
            if (chunk_length == 0) fail(source, "empty JSON chunk");
            out.json.assign(reinterpret_cast<const char*>(file.data() + offset), chunk_length);
            // JSON chunks are padded with spaces; trailing NULs are a common writer bug we tolerate.
            while (!out.json.empty() && (out.json.back() == ' ' || out.json.back() == '\0')) out.json.pop_back();
            have_json = true;
        } else if (type == kBinChunk) {
            if (out.bin) fail(source, "duplicate BIN chunk");
            if (index != 1) fail(source, "BIN chunk must directly follow the JSON chunk");
            if (chunk_length == 0) fail(source, "empty BIN chunk");
            out.bin.emplace(file.begin() + long(offset), file.begin() + long(offset + chunk_length));
        }
        // Chunks of other types are skipped, as the specification requires.
        offset += chunk_length;
    }
    return out;
}

}  // namespace parallax
