// decode_image_rgba8 (PNG/JPEG through stb_image, the glTF texture path) on arbitrary bytes.
#include <cstdlib>

#include "render/image/image_io.hpp"
#include "base/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    try {
        const parallax::TextureImage image = parallax::decode_image_rgba8(data, size, "fuzz");
        if (image.rgba8.size() != size_t(image.width) * image.height * 4) std::abort();
    } catch (const parallax::InputError&) {
    }
    return 0;
}
