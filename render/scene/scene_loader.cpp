// load_scene: one entry point for every scene source, chosen by the file's extension.
#include <algorithm>
#include <cctype>

#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"

namespace parallax {

Scene load_scene(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    if (ext == ".gltf" || ext == ".glb") return load_gltf(file);
    if (ext == ".json") return load_scene_file(file);
    throw InputError(file.string() + ": unknown scene type (expected .gltf, .glb or .json)");
}

}  // namespace parallax
