// load_gltf: file -> GLB container check -> JSON check -> resources fetched and checked
// -> tinygltf parse (sandboxed: in-memory files only) -> accessor data check -> Scene.
// Each stage rejects what the next one would trust, so tinygltf only ever sees input
// that cannot make it read out of bounds.
#include <tiny_gltf.h>

#include <algorithm>
#include <cctype>

#include "base/file_bytes.hpp"
#include "base/strict_json.hpp"
#include "render/image/image_io.hpp"
#include "render/scene/glb_container.hpp"
#include "render/scene/gltf_accessor.hpp"
#include "render/scene/gltf_json_check.hpp"
#include "render/scene/gltf_resources.hpp"
#include "render/scene/gltf_scene_builder.hpp"
#include "render/scene/scene_loader.hpp"

namespace parallax {
namespace {

constexpr uint64_t kMaxGltfBytes = uint64_t(1) << 31;

struct LoadContext {
    const GltfResources* resources;
    std::string source;
    std::string image_error;  // set by the image callback; tinygltf's own message is vaguer
};

bool file_exists(const std::string& path, void* user) {
    return static_cast<LoadContext*>(user)->resources->files.count(path) != 0;
}

std::string expand_path(const std::string& path, void*) { return path; }

bool read_whole_file(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user) {
    const auto& files = static_cast<LoadContext*>(user)->resources->files;
    const auto it = files.find(path);
    if (it == files.end()) {
        if (err) *err += "not in the checked resource table: " + path;
        return false;
    }
    *out = it->second;
    return true;
}

bool refuse_write(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
    if (err) *err += "writing is not allowed while loading";
    return false;
}

bool decode_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                  const unsigned char* bytes, int size, void* user) {
    auto* ctx = static_cast<LoadContext*>(user);
    try {
        TextureImage decoded = decode_image_rgba8(bytes, size_t(std::max(size, 0)), ctx->source + ": /images/" + std::to_string(index));
        image->width = int(decoded.width);
        image->height = int(decoded.height);
        image->component = 4;
        image->bits = 8;
        image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
        image->image = std::move(decoded.rgba8);
        return true;
    } catch (const InputError& e) {
        ctx->image_error = e.what();
        if (err) *err += e.what();
        return false;
    }
}

std::string first_line(const std::string& text) {
    std::string line = text.substr(0, text.find('\n'));
    return line.empty() ? "tinygltf could not parse the file" : line;
}

tinygltf::Model parse_with_tinygltf(const std::string& json_text, LoadContext& ctx) {
    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks({&file_exists, &expand_path, &read_whole_file, &refuse_write, &ctx});
    loader.SetImageLoader(&decode_image, &ctx);
    tinygltf::Model model;
    std::string err, warn;
    // Base dir "": every URI is a key of the resource table, never a path on disk.
    const bool ok = loader.LoadASCIIFromString(&model, &err, &warn, json_text.c_str(),
                                               static_cast<unsigned int>(json_text.size()), "");
    if (!ctx.image_error.empty()) throw InputError(ctx.image_error);
    if (!ok) throw InputError(ctx.source + ": " + first_line(err));
    return model;
}

std::string extension_of(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return ext;
}

}  // namespace

Scene load_gltf(const std::filesystem::path& file) {
    const std::string source = file.string();
    const std::vector<uint8_t> bytes = read_file_bytes(file, kMaxGltfBytes, source);
    const bool is_glb = looks_like_glb(bytes) || extension_of(file) == ".glb";
    GlbContents contents;
    if (is_glb) {
        contents = parse_glb(bytes, source);
    } else {
        contents.json.assign(bytes.begin(), bytes.end());
    }
    // The glTF spec forbids a byte order mark; nlohmann would silently skip it.
    if (contents.json.rfind("\xEF\xBB\xBF", 0) == 0) throw InputError(source + ": invalid JSON: byte order mark is not allowed");
    nlohmann::json root = strict::parse(contents.json, source);
    check_gltf_json(root, source);
    const auto folder = std::filesystem::absolute(file).parent_path();
    const GltfResources resources = prepare_gltf_resources(root, folder, contents.bin, is_glb, source);
    LoadContext ctx{&resources, source, {}};
    tinygltf::Model model = parse_with_tinygltf(root.dump(), ctx);
    check_accessor_data(model, source);
    Scene scene = build_scene_from_gltf(model, root, source);
    scene.name = file.filename().string();
    return scene;
}

}  // namespace parallax
