#pragma once
// Every byte a glTF file refers to (buffers, image files, data URIs, the GLB BIN chunk)
// is fetched and checked here, before tinygltf parses the JSON. The JSON is rewritten so
// that each URI names an entry of an in-memory file table, and tinygltf reads only that
// table: it never opens a file itself, so it can neither leave the glTF's folder nor
// read a file that was not checked.
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace parallax {

struct GltfResources {
    std::map<std::string, std::vector<uint8_t>> files;  // synthetic URI -> bytes
    std::vector<bool> buffer_available;                 // false: placeholder, data not fetched
};

// `root` has passed check_gltf_json. Throws InputError("<source>: /buffers/N...: ...").
GltfResources prepare_gltf_resources(nlohmann::json& root, const std::filesystem::path& folder,
                                     const std::optional<std::vector<uint8_t>>& glb_bin,
                                     bool is_glb, const std::string& source);

}  // namespace parallax
