#pragma once
// OpenEXR reading shared by read_exr_raw and load_hdr_image (internal to parallax_image).
#include <filesystem>
#include <string>

#include "render/scene/scene.hpp"

namespace parallax {

// Float RGBA of the first part's data window (the region OpenEXR's environment-map
// conventions map to the sphere) and its layout (`envmap` attribute; lat-long when absent).
// Y-only images become grey; luminance/chroma images are converted to RGB. Throws
// InputError for anything OpenEXR rejects and for a cube that is not N x 6N pixels.
HdrImage read_exr_first_part(const std::filesystem::path& file, const std::string& source);

}  // namespace parallax
