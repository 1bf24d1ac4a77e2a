// Linear radiance out: 32-bit float RGB (exact, so tests can compare radiance without
// half-float rounding), ZIP-compressed (lossless, fast to decode).
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>

#include <exception>

#include "base/atomic_file.hpp"
#include "render/image/image_io.hpp"
#include "render/image/image_limits.hpp"

namespace parallax {

void write_exr_rgb(const std::filesystem::path& file, uint32_t width, uint32_t height,
                   const float* rgba) {
    check_image_size(width, height, file.string());
    write_atomically(file, [&](const std::filesystem::path& tmp) {
        try {
            Imf::Header header(static_cast<int>(width), static_cast<int>(height));
            header.compression() = Imf::ZIP_COMPRESSION;
            const char* names[3] = {"R", "G", "B"};
            Imf::FrameBuffer fb;
            // OpenEXR's Slice takes a mutable pointer but only reads it when writing.
            char* base = const_cast<char*>(reinterpret_cast<const char*>(rgba));
            for (int c = 0; c < 3; ++c) {
                header.channels().insert(names[c], Imf::Channel(Imf::FLOAT));
                fb.insert(names[c], Imf::Slice(Imf::FLOAT, base + c * sizeof(float), 4 * sizeof(float),
                                               4 * sizeof(float) * width));
            }
            Imf::OutputFile out(tmp.c_str(), header);
            out.setFrameBuffer(fb);
            out.writePixels(int(height));
            return true;
        } catch (const std::exception& e) {
            throw InputError(file.string() + ": cannot write OpenEXR image: " + e.what());
        }
    });
}

}  // namespace parallax
