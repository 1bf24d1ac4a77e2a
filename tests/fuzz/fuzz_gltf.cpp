// load_gltf on arbitrary bytes: GLB container, JSON checks, resources, tinygltf, accessor
// data, scene building. The only acceptable failure is InputError; anything else (another
// exception, a sanitizer report, an allocation over -malloc_limit_mb) is a bug.
#include <cstring>

#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const parallax::fuzz::InputFolder folder;
    // The extension only matters when the magic is absent: ".glb" then takes the GLB path.
    const bool glb_magic = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    const bool as_glb = glb_magic || (size > 0 && data[0] == 'g');
    const auto file = folder.write(as_glb ? "model.glb" : "model.gltf", data, size);
    try {
        parallax::load_gltf(file);
    } catch (const parallax::InputError&) {
    }
    return 0;
}
