#include "render/image/exr_reader.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>

#include <exception>
#include <system_error>
#include <vector>

#include "render/image/image_limits.hpp"
#include "runtime/input_error.hpp"

namespace parallax {
namespace {

struct Window {
    Imath::Box2i box;
    int64_t width;
    int64_t height;
};

Window checked_data_window(const Imf::Header& header, const std::string& source) {
    const Imath::Box2i box = header.dataWindow();
    // int64 so that a fuzzed window like [INT_MIN, INT_MAX] cannot overflow.
    const int64_t width = int64_t(box.max.x) - int64_t(box.min.x) + 1;
    const int64_t height = int64_t(box.max.y) - int64_t(box.min.y) + 1;
    check_image_size(width, height, source);
    return {box, width, height};
}

// Luminance/chroma files (Y, RY, BY with subsampled chroma) need OpenEXR's own RGB
// reconstruction; the generic path below cannot express subsampled slices as RGB.
HdrImage read_yca(const std::filesystem::path& file, const std::string& source) {
    Imf::RgbaInputFile in(file.c_str());
    const Window w = checked_data_window(in.header(), source);
    std::vector<Imf::Rgba> pixels(size_t(w.width * w.height));
    // OpenEXR addresses pixels by absolute coordinates: base + x + y * stride. The base
    // lies outside the array when the window does not start at 0, so compute it as an
    // integer rather than by (undefined) out-of-range pointer arithmetic.
    const intptr_t offset = (intptr_t(w.box.min.x) + intptr_t(w.box.min.y) * intptr_t(w.width)) *
                            intptr_t(sizeof(Imf::Rgba));
    in.setFrameBuffer(reinterpret_cast<Imf::Rgba*>(reinterpret_cast<intptr_t>(pixels.data()) - offset),
                      1, size_t(w.width));
    in.readPixels(w.box.min.y, w.box.max.y);
    HdrImage image;
    image.width = uint32_t(w.width);
    image.height = uint32_t(w.height);
    image.rgba.resize(pixels.size() * 4);
    for (size_t i = 0; i < pixels.size(); ++i) {
        image.rgba[i * 4 + 0] = float(pixels[i].r);
        image.rgba[i * 4 + 1] = float(pixels[i].g);
        image.rgba[i * 4 + 2] = float(pixels[i].b);
        image.rgba[i * 4 + 3] = float(pixels[i].a);
    }
    return image;
}

void insert_channel(Imf::FrameBuffer& fb, const char* name, float* first, const Window& w,
                    double fill) {
    fb.insert(name, Imf::Slice::Make(Imf::FLOAT, first, w.box, sizeof(float) * 4,
                                     sizeof(float) * 4 * size_t(w.width), 1, 1, fill));
}

HdrImage read_flat(Imf::InputFile& in, const std::string& source) {
    const Imf::ChannelList& channels = in.header().channels();
    const bool has_rgb = channels.findChannel("R") || channels.findChannel("G") || channels.findChannel("B");
    const bool has_y = channels.findChannel("Y") != nullptr;
    if (!has_rgb && !has_y) throw InputError(source + ": no R, G, B or Y channel in the first part");
    const Window w = checked_data_window(in.header(), source);
    HdrImage image;
    image.width = uint32_t(w.width);
    image.height = uint32_t(w.height);
    image.rgba.assign(size_t(w.width * w.height) * 4, 0.0f);
    Imf::FrameBuffer fb;
    float* base = image.rgba.data();
    if (has_rgb) {
        insert_channel(fb, "R", base + 0, w, 0.0);
        insert_channel(fb, "G", base + 1, w, 0.0);
        insert_channel(fb, "B", base + 2, w, 0.0);
    } else {
        insert_channel(fb, "Y", base + 0, w, 0.0);
    }
    insert_channel(fb, "A", base + 3, w, 1.0);
    in.setFrameBuffer(fb);
    in.readPixels(w.box.min.y, w.box.max.y);
    if (!has_rgb) {
        for (size_t i = 0; i < image.rgba.size(); i += 4) image.rgba[i + 1] = image.rgba[i + 2] = image.rgba[i];
    }
    return image;
}

// The `envmap` attribute says how the pixels cover the sphere; none means a plain image,
// which the renderer treats as lat-long. A cube must be six square faces stacked
// vertically (ImfEnvmap.h): anything else would be sampled across face boundaries, so it
// is refused before any pixel is decoded.
MapLayout map_layout(const Imf::Header& header, const std::string& source) {
    if (!Imf::hasEnvmap(header)) return MapLayout::LatLong;
    const Imf::Envmap type = Imf::envmap(header);
    if (type == Imf::ENVMAP_LATLONG) return MapLayout::LatLong;
    if (type != Imf::ENVMAP_CUBE) throw InputError(source + ": unknown envmap type " + std::to_string(int(type)));
    const Window w = checked_data_window(header, source);
    if (w.height != 6 * w.width) {
        throw InputError(source + ": envmap=cube needs six square faces stacked vertically (N x 6N pixels), " +
                         "data window is " + std::to_string(w.width) + "x" + std::to_string(w.height));
    }
    return MapLayout::Cube;
}

}  // namespace

HdrImage read_exr_first_part(const std::filesystem::path& file, const std::string& source) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(source + ": file not found");
    try {
        // InputFile reads part 0 of a multi-part file and the base level of a tiled one.
        Imf::InputFile in(file.c_str());
        const Imf::ChannelList& channels = in.header().channels();
        const bool yca = !channels.findChannel("R") && channels.findChannel("Y") &&
                         (channels.findChannel("RY") || channels.findChannel("BY"));
        const MapLayout layout = map_layout(in.header(), source);
        HdrImage image = yca ? read_yca(file, source) : read_flat(in, source);
        image.layout = layout;
        return image;
    } catch (const InputError&) {
        throw;
    } catch (const std::exception& e) {
        // OpenEXR reports corrupt files (and deep images, which we do not read) by throwing.
        throw InputError(source + ": cannot read OpenEXR image: " + e.what());
    }
}

}  // namespace parallax
