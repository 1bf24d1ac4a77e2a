#include "runtime/contact_sheet.hpp"

#include <algorithm>
#include <stdexcept>

#include "runtime/frame/plot_canvas.hpp"

namespace parallax {
namespace {

constexpr uint32_t kGutter = 4;
constexpr uint8_t kGutterGrey = 32;
constexpr PlotColor kTextGrey{220, 220, 220, 255};
constexpr int kTitleScale = 2;
// Rows of text under a thumbnail (caption) and over the grid (title), gaps included.
constexpr uint32_t kCaptionBand = 7 + 6;
constexpr uint32_t kTitleBand = 7 * kTitleScale + 8;

// Large when it fits the sheet's width, else small, else cut with "..." (a one-thumbnail
// sheet): never past the edge.
void draw_title(Canvas& canvas, std::string title, int width) {
    int scale = text_width(title, kTitleScale) <= width ? kTitleScale : 1;
    if (scale == 1)
        while (title.size() > 3 && text_width(title, 1) > width) title = title.substr(0, title.size() - 4) + "...";
    canvas.text(int(kGutter), int(kGutter + 2), title, kTextGrey, scale);
}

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

ContactSheet make_contact_sheet(const std::vector<Thumbnail>& thumbnails, int columns,
                                const ContactSheetText& text) {
    if (thumbnails.empty()) throw std::invalid_argument("contact sheet: no thumbnails");
    if (columns < 1) throw std::invalid_argument("contact sheet: columns < 1");
    if (!text.captions.empty() && text.captions.size() != thumbnails.size())
        throw std::invalid_argument("contact sheet: captions must be one per thumbnail");
    uint32_t cell_w = 1, cell_h = 1;
    for (const Thumbnail& t : thumbnails) {
        cell_w = std::max(cell_w, t.width);
        cell_h = std::max(cell_h, t.height);
    }
    const uint32_t caption_h = text.captions.empty() ? 0 : kCaptionBand;
    const uint32_t title_h = text.title.empty() ? 0 : kTitleBand;
    const uint32_t cols = std::min<uint32_t>(uint32_t(columns), uint32_t(thumbnails.size()));
    const uint32_t rows = uint32_t((thumbnails.size() + cols - 1) / cols);
    const uint32_t row_h = cell_h + caption_h + kGutter;
    RgbaImage image;
    image.width = int(kGutter + cols * (cell_w + kGutter));
    image.height = int(title_h + kGutter + rows * row_h);
    image.pixels.assign(size_t(image.width) * size_t(image.height) * 4, kGutterGrey);
    for (size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 255;
    Canvas canvas{image};
    if (!text.title.empty()) draw_title(canvas, text.title, image.width - int(2 * kGutter));
    for (size_t i = 0; i < thumbnails.size(); ++i) {
        const Thumbnail& t = thumbnails[i];
        const uint32_t x0 = kGutter + uint32_t(i % cols) * (cell_w + kGutter);
        const uint32_t y0 = title_h + kGutter + uint32_t(i / cols) * row_h;
        for (uint32_t y = 0; y < t.height; ++y)
            std::copy_n(t.rgba.begin() + size_t(y) * t.width * 4, size_t(t.width) * 4,
                        image.pixels.begin() + (size_t(y0 + y) * size_t(image.width) + x0) * 4);
        if (caption_h > 0) canvas.text(int(x0), int(y0 + cell_h + 4), text.captions[i], kTextGrey);
    }
    ContactSheet sheet;
    sheet.width = uint32_t(image.width);
    sheet.height = uint32_t(image.height);
    sheet.rgba = std::move(image.pixels);
    return sheet;
}

}  // namespace parallax
