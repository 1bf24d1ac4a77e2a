#pragma once
// A contact sheet: a grid of small frame thumbnails in one RGBA8 image, so a replay can be
// judged at a glance (did the view move with the head, did the governor blur it) without
// opening dozens of panel PNGs. Thumbnails are kept in memory; panels are not.
#include <cstdint>
#include <string>
#include <vector>

namespace parallax {

struct Thumbnail {
    int64_t frame = 0;
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;  // rows top to bottom
};

// Box-filtered down to `max_width` wide (aspect kept; never enlarged). The filter averages
// in the encoded sRGB values: good enough for a preview, and cheap.
Thumbnail make_thumbnail(int64_t frame, uint32_t width, uint32_t height, const uint8_t* rgba,
                         uint32_t max_width);

struct ContactSheet {
    uint32_t width = 0, height = 0;
    std::vector<uint8_t> rgba;
};

// What the sheet says in words: a title row over the grid (empty: none) and one caption
// under each thumbnail (which frame, when; empty vector: none), so a sheet read on its own
// says what it shows.
struct ContactSheetText {
    std::string title;
    std::vector<std::string> captions;  // one per thumbnail, or none
};

// Thumbnails in reading order, `columns` per row, separated by a 4-pixel dark gutter.
// Thumbnails of different sizes are placed top-left in cells of the largest size.
// Throws std::invalid_argument when there are none, columns < 1, or captions are given
// but not one per thumbnail.
ContactSheet make_contact_sheet(const std::vector<Thumbnail>& thumbnails, int columns,
                                const ContactSheetText& text = {});

}  // namespace parallax
