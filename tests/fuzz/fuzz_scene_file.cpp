// load_scene_file on arbitrary JSON, next to a small valid glTF (model.gltf, a
// triangle) and a 4x2 Radiance map (sky.hdr) that inputs may reference.
#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

namespace {

// A minimal uncompressed Radiance file: 4x2 RGBE pixels, values 1.0 (mantissa 128, exponent 129).
std::string tiny_radiance_map() {
    std::string text = "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 4\n";
    for (int i = 0; i < 8; ++i) text += std::string("\x80\x80\x80\x81", 4);
    return text;
}

// The input's folder, with the files scene inputs may name.
struct SceneFolder {
    parallax::fuzz::InputFolder folder;
    SceneFolder() {
        std::filesystem::copy_file(std::filesystem::path(PARALLAX_SOURCE_DIR) / "tests/fuzz/seeds/scene_file/model.gltf",
                                   folder.path() / "model.gltf");
        folder.write("sky.hdr", tiny_radiance_map());
    }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const SceneFolder scene_folder;
    const auto file = scene_folder.folder.write("scene.json", data, size);
    try {
        parallax::load_scene_file(file);
    } catch (const parallax::InputError&) {
    }
    return 0;
}
