#include "runtime/panel_error.hpp"

#include "runtime/antialiasing_error.hpp"

namespace parallax {

ImageError panel_error(const StereoImages& reference, const StereoImages& test, const PanelWeights& weights) {
    ImageErrorAccumulator error;
    for (size_t eye = 0; eye < 2; ++eye)
        error.add(decode_srgb(reference.panel[eye]), decode_srgb(test.panel[eye]), weights[eye]);
    return error.result();
}

}  // namespace parallax
