#pragma once
// Writing small OpenEXR environment maps for the tests: uniform grey, with an `envmap`
// attribute, in any size (including the malformed ones the loader must refuse).
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>

#include <filesystem>
#include <vector>

namespace parallax::testing {

inline void write_envmap_exr(const std::filesystem::path& file, int width, int height, Imf::Envmap layout) {
    Imf::Header header(width, height);
    Imf::addEnvmap(header, layout);
    Imf::RgbaOutputFile out(file.c_str(), header, Imf::WRITE_RGBA);
    std::vector<Imf::Rgba> pixels(size_t(width) * size_t(height), Imf::Rgba(0.5f, 0.5f, 0.5f, 1.0f));
    out.setFrameBuffer(pixels.data(), 1, size_t(width));
    out.writePixels(height);
}

}  // namespace parallax::testing
