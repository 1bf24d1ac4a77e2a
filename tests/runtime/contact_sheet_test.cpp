// The replay's contact sheet says in words what it shows: a title over the grid and, under
// each thumbnail, which frame it is and when it was shown.
#include <gtest/gtest.h>

#include <stdexcept>

#include "runtime/contact_sheet.hpp"

namespace parallax {
namespace {

Thumbnail flat_thumbnail(int64_t frame, uint8_t value) {
    Thumbnail t;
    t.frame = frame;
    t.width = 40;
    t.height = 20;
    t.rgba.assign(size_t(t.width) * t.height * 4, value);
    return t;
}

// Pixels in rows [y0, y1) and columns [x0, x1) that are neither the gutter grey nor a thumbnail.
int ink(const ContactSheet& sheet, uint32_t x0, uint32_t x1, uint32_t y0, uint32_t y1) {
    int count = 0;
    for (uint32_t y = y0; y < y1; ++y)
        for (uint32_t x = x0; x < x1; ++x) count += sheet.rgba[(size_t(y) * sheet.width + x) * 4] > 100;
    return count;
}

TEST(ContactSheet, HasATitleAndACaptionUnderEveryThumbnail) {
    const std::vector<Thumbnail> thumbnails{flat_thumbnail(0, 0), flat_thumbnail(44, 0), flat_thumbnail(89, 0)};
    const ContactSheet plain = make_contact_sheet(thumbnails, 2);
    const ContactSheet sheet = make_contact_sheet(thumbnails, 2, {"replay title", {"frame 0", "frame 44", "frame 89"}});
    EXPECT_EQ(plain.width, sheet.width);
    ASSERT_GT(sheet.height, plain.height);  // a title band and two caption bands
    EXPECT_EQ(ink(plain, 0, plain.width, 0, plain.height), 0);  // black thumbnails, grey gutter, no text
    const uint32_t title_band = 7 * 2 + 8, caption_band = 13, row = 20 + caption_band + 4;
    EXPECT_GT(ink(sheet, 0, sheet.width, 0, title_band), 20) << "title";
    for (uint32_t i = 0; i < 3; ++i) {
        const uint32_t x0 = 4 + (i % 2) * 44, y0 = title_band + 4 + (i / 2) * row + 20;
        EXPECT_GT(ink(sheet, x0, x0 + 40, y0, y0 + caption_band), 10) << "caption " << i;
    }
    // The thumbnails themselves carry no text: the rows of the first one are untouched.
    EXPECT_EQ(ink(sheet, 4, 44, title_band + 4, title_band + 4 + 20), 0);
}

// A title wider than the sheet is drawn smaller, then cut: its ink stays inside the image
// and ends before the right gutter.
TEST(ContactSheet, ALongTitleStaysInsideTheSheet) {
    const std::vector<Thumbnail> one{flat_thumbnail(0, 0)};
    const ContactSheet sheet = make_contact_sheet(one, 1, {std::string(200, 'W'), {}});
    EXPECT_GT(ink(sheet, 0, sheet.width, 0, 22), 20);
    EXPECT_EQ(ink(sheet, sheet.width - 4, sheet.width, 0, 22), 0);
}

TEST(ContactSheet, RefusesCaptionsThatAreNotOnePerThumbnail) {
    const std::vector<Thumbnail> thumbnails{flat_thumbnail(0, 0), flat_thumbnail(1, 0)};
    EXPECT_THROW(make_contact_sheet(thumbnails, 2, {"", {"only one"}}), std::invalid_argument);
}

}  // namespace
}  // namespace parallax
