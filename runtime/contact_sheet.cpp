#include "runtime/contact_sheet.hpp"

#include <algorithm>
#include <stdexcept>

namespace parallax {
namespace {

constexpr uint32_t kGutter = 4;
constexpr uint8_t kGutterGrey = 32;

}  // namespace

Thumbnail make_thumbnail(int64_t frame, uint32_t width, uint32_t height, const uint8_t* rgba,
                         uint32_t max_width) {
    Thumbnail t;
    t.frame = frame;
    if (width == 0 || height == 0) return t;
    // Integer box factor: every output pixel averages whole source pixels, so the result is
    // a pure function of the input (offline replays compare sheets byte for byte).
    const uint32_t factor = std::max<uint32_t>(1, (width + max_width - 1) / std::max<uint32_t>(1, max_width));
    t.width = width / factor;
    t.height = height / factor;
    t.rgba.assign(size_t(t.width) * t.height * 4, 0);
    for (uint32_t y = 0; y < t.height; ++y)
        for (uint32_t x = 0; x < t.width; ++x)
            for (uint32_t c = 0; c < 4; ++c) {
                uint32_t sum = 0;
                for (uint32_t dy = 0; dy < factor; ++dy)
                    for (uint32_t dx = 0; dx < factor; ++dx)
                        sum += rgba[(size_t(y * factor + dy) * width + (x * factor + dx)) * 4 + c];
                t.rgba[(size_t(y) * t.width + x) * 4 + c] = uint8_t(sum / (factor * factor));
            }
    return t;
}

ContactSheet make_contact_sheet(const std::vector<Thumbnail>& thumbnails, int columns) {
    if (thumbnails.empty()) throw std::invalid_argument("contact sheet: no thumbnails");
    if (columns < 1) throw std::invalid_argument("contact sheet: columns < 1");
    uint32_t cell_w = 1, cell_h = 1;
    for (const Thumbnail& t : thumbnails) {
        cell_w = std::max(cell_w, t.width);
        cell_h = std::max(cell_h, t.height);
    }
    const uint32_t cols = std::min<uint32_t>(uint32_t(columns), uint32_t(thumbnails.size()));
    const uint32_t rows = uint32_t((thumbnails.size() + cols - 1) / cols);
    ContactSheet sheet;
    sheet.width = kGutter + cols * (cell_w + kGutter);
    sheet.height = kGutter + rows * (cell_h + kGutter);
    sheet.rgba.assign(size_t(sheet.width) * sheet.height * 4, kGutterGrey);
    for (size_t i = 3; i < sheet.rgba.size(); i += 4) sheet.rgba[i] = 255;
    for (size_t i = 0; i < thumbnails.size(); ++i) {
        const Thumbnail& t = thumbnails[i];
        const uint32_t x0 = kGutter + uint32_t(i % cols) * (cell_w + kGutter);
        const uint32_t y0 = kGutter + uint32_t(i / cols) * (cell_h + kGutter);
        for (uint32_t y = 0; y < t.height; ++y)
            std::copy_n(t.rgba.begin() + size_t(y) * t.width * 4, size_t(t.width) * 4,
                        sheet.rgba.begin() + (size_t(y0 + y) * sheet.width + x0) * 4);
    }
    return sheet;
}

}  // namespace parallax
