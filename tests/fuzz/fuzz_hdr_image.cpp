// load_hdr_image on arbitrary bytes: OpenEXR (scanline, tiled, multi-part, deep, luminance/
// chroma, envmap attribute) and Radiance .hdr, chosen by magic. An accepted image must be
// sanitised: finite, non-negative RGB, alpha in [0, 1], width x height x 4 floats.
#include <cmath>
#include <cstdlib>

#include "render/image/image_io.hpp"
#include "base/input_error.hpp"
#include "tests/fuzz/fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    static const parallax::fuzz::InputFolder folder;
    const auto file = folder.write("map", data, size);
    try {
        const parallax::HdrImage image = parallax::load_hdr_image(file);
        if (image.rgba.size() != size_t(image.width) * image.height * 4) std::abort();
        for (size_t i = 0; i < image.rgba.size(); ++i) {
            const float v = image.rgba[i];
            if (!std::isfinite(v) || v < 0.0f || (i % 4 == 3 && v > 1.0f)) std::abort();
        }
    } catch (const parallax::InputError&) {
    }
    return 0;
}
