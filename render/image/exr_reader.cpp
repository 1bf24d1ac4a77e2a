#include "render/image/exr_reader.hpp"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfRgbaFile.h>
#include <ImfStandardAttributes.h>

#include <cstdio>
#include <exception>
#include <fstream>
#include <system_error>
#include <utility>
#include <vector>

#include "render/image/image_limits.hpp"
#include "base/input_error.hpp"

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

// Size in the file of an attribute type OpenEXR reads at a fixed size whatever the file
// declares; 0 for the types whose size the declaration gives.
uint32_t fixed_attribute_size(const std::string& type) {
    static const std::pair<const char*, uint32_t> kSizes[] = {
        {"box2i", 16}, {"box2f", 16}, {"chromaticities", 32}, {"compression", 1}, {"deepImageState", 1},
        {"double", 8}, {"envmap", 1}, {"float", 4}, {"int", 4}, {"keycode", 28}, {"lineOrder", 1},
        {"m33f", 36}, {"m33d", 72}, {"m44f", 64}, {"m44d", 128}, {"rational", 8}, {"tiledesc", 9},
        {"timecode", 8}, {"v2i", 8}, {"v2f", 8}, {"v2d", 16}, {"v3i", 12}, {"v3f", 12}, {"v3d", 24}};
    for (const auto& [name, size] : kSizes)
        if (type == name) return size;
    return 0;
}

// Attribute names and types as text for a one-line message: bytes outside printable ASCII
// (a damaged header has any) as \xNN.
std::string printable(const std::string& text) {
    std::string out;
    for (const unsigned char c : text) {
        if (c >= 0x20 && c < 0x7f) {
            out += char(c);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", c);
            out += hex;
        }
    }
    return out;
}

uint32_t read_u32_le(const std::vector<char>& data, size_t at) {
    return uint32_t(uint8_t(data[at])) | uint32_t(uint8_t(data[at + 1])) << 8 |
           uint32_t(uint8_t(data[at + 2])) << 16 | uint32_t(uint8_t(data[at + 3])) << 24;
}

// The attributes whose reading OpenEXR does not bound by their declared size: a channel
// list (read up to its terminating empty name) must end inside it, a preview image
// (width, height, RGBA8 pixels) must be exactly as large as its pixels.
std::string attribute_content_problem(const std::string& type, const std::vector<char>& data) {
    if (type == "chlist") {
        size_t at = 0;
        while (at < data.size() && data[at] != '\0') {
            while (at < data.size() && data[at] != '\0') ++at;  // channel name
            at += 1 + 16;  // its terminator, pixel type, pLinear + reserved, x and y sampling
        }
        if (at + 1 != data.size()) return "channel list does not end where its size says";
    } else if (type == "preview") {
        if (data.size() < 8) return "preview shorter than its header";
        const uint64_t w = read_u32_le(data, 0), h = read_u32_le(data, 4);
        if (8 + w * h * 4 != data.size()) return "preview size does not match its pixels";
    }
    return "";
}

// OpenEXR allocates each header attribute at the size the file declares (an unknown type),
// or at a size its content declares (a preview's width x height), before reading it; and
// reads fixed-size types at their own size whatever the file says, so a lying size makes
// it parse the rest of the header from the wrong place. A 300-byte file thereby made it
// allocate 1.2 GB (found by fuzzing). The headers are walked here first, from the file
// itself: every attribute must fit in the file, fixed-size ones must declare their size,
// and channel lists and previews must match theirs. Layout (OpenEXR file layout,
// "Header"): magic, version (bit 10: long names, bit 12: multi-part), then per part
// attributes of name\0 type\0 int32 size, data, ended by an empty name; a multi-part
// file ends its list of headers with one more empty name.
void check_exr_header(const std::filesystem::path& file, const std::string& source) {
    std::ifstream in(file, std::ios::binary);
    const uint64_t file_size = std::filesystem::file_size(file);
    const auto fail = [&](const std::string& problem) {
        throw InputError(source + ": cannot read OpenEXR image: " + problem);
    };
    uint8_t head[8];
    if (!in.read(reinterpret_cast<char*>(head), 8)) fail("file ends inside the version field");
    const bool long_names = head[5] & 0x04, multi_part = head[5] & 0x10;
    const size_t max_name = long_names ? 255 : 31;
    const auto read_name = [&](std::string& name) {
        name.clear();
        for (char c; in.get(c) && c != '\0';) {
            if (name.size() == max_name) fail("attribute name or type longer than " + std::to_string(max_name) + " bytes");
            name += c;
        }
        if (!in) fail("file ends inside the header");
    };
    std::string name, type;
    std::vector<char> data;
    for (int part = 0;; ++part) {
        read_name(name);
        if (name.empty()) {
            if (!multi_part || part == 0) fail("empty header");
            return;  // the empty header that ends a multi-part file's list
        }
        for (; !name.empty(); read_name(name)) {
            read_name(type);
            int32_t size = 0;
            name = printable(name), type = printable(type);
            if (!in.read(reinterpret_cast<char*>(&size), 4)) fail("file ends inside attribute " + name);
            const uint64_t left = file_size - uint64_t(in.tellg());
            if (size < 0 || uint64_t(size) > left) {
                fail("attribute " + name + " declares " + std::to_string(size) + " bytes, the file has " +
                     std::to_string(left) + " left");
            }
            const uint32_t fixed = fixed_attribute_size(type);
            if (fixed != 0 && uint32_t(size) != fixed) {
                fail("attribute " + name + " of type " + type + " declares " + std::to_string(size) +
                     " bytes, the type has " + std::to_string(fixed));
            }
            if (type == "chlist" || type == "preview" || name == "dataWindow") {
                data.resize(size_t(size));
                in.read(data.data(), size);
                if (const std::string problem = attribute_content_problem(type, data); !problem.empty())
                    fail("attribute " + name + ": " + problem);
                // OpenEXR sizes its line buffers from the data window when the file is opened
                // (a 2^28-pixel-wide window took 1.6 GB, found by fuzzing): check it first.
                if (name == "dataWindow" && type == "box2i") {
                    const auto coord = [&](size_t i) { return int64_t(int32_t(read_u32_le(data, i * 4))); };
                    const int64_t width = coord(2) - coord(0) + 1, height = coord(3) - coord(1) + 1;
                    check_image_size(width, height, source);
                    check_image_data_size(width, height, file_size, kMaxExrPixelsPerByte, source);
                }
            } else {
                in.seekg(size, std::ios::cur);
            }
        }
        if (!multi_part) return;
    }
}

}  // namespace

HdrImage read_exr_first_part(const std::filesystem::path& file, const std::string& source) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(source + ": file not found");
    check_exr_header(file, source);
    try {
        // InputFile reads part 0 of a multi-part file and the base level of a tiled one.
        Imf::InputFile in(file.c_str());
        const Imf::ChannelList& channels = in.header().channels();
        const bool yca = !channels.findChannel("R") && channels.findChannel("Y") &&
                         (channels.findChannel("RY") || channels.findChannel("BY"));
        // Before any pixel buffer exists: a truncated file (offset table with holes) or a
        // header claiming more pixels than the file can hold is refused.
        if (!in.isComplete()) throw InputError(source + ": incomplete OpenEXR file (truncated or damaged)");
        const Window w = checked_data_window(in.header(), source);
        check_image_data_size(w.width, w.height, std::filesystem::file_size(file), kMaxExrPixelsPerByte, source);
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
