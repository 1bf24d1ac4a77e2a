#pragma once
// OpenEXR reading shared by read_exr_raw and load_hdr_image (internal to parallax_image).
#include <filesystem>
#include <string>

#include "render/scene/scene.hpp"

namespace parallax {

// Float RGBA of the first part's data window (the region OpenEXR's lat-long convention
// maps to the sphere). Y-only images become grey; luminance/chroma images are converted
// to RGB. Throws InputError for anything OpenEXR rejects.
HdrImage read_exr_first_part(const std::filesystem::path& file, const std::string& source);

}  // namespace parallax
