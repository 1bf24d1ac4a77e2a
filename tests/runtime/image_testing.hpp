#pragma once
// Small linear RGBA images for the image-metric tests.
#include <cstddef>
#include <vector>

namespace parallax::testing {

// `pixels` pixels of grey `v`, alpha 1.
inline std::vector<float> grey(size_t pixels, float v) {
    std::vector<float> image(pixels * 4, v);
    for (size_t i = 3; i < image.size(); i += 4) image[i] = 1.0f;
    return image;
}

}  // namespace parallax::testing
