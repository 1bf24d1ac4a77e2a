// Golden-image regression: the default scene and two Khronos sample models rendered on
// the default device must match the committed panel images in tests/golden/. This test
// only compares; scripts/update-goldens.sh rewrites the images (golden_update.cpp).
//
// Tolerance: every colour channel within kTolerance/255 of the golden. The renderer is
// deterministic on one device: rendered twice on this machine's lavapipe the panels are
// identical, and the committed goldens match a fresh render with a largest difference of
// 0/255 (docs/rendering.md, "Golden images"). The 1/255 left is for a different CPU
// running the same lavapipe (LLVM may fuse or reorder float operations differently),
// where an 8-bit value sitting on a rounding boundary can go either way. Anything larger
// is a change in what is rendered, and the images must be looked at and re-baselined
// on purpose. On failure the rendered and diff images go to <build>/test-output/.
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image/image_io.hpp"
#include "tests/render/golden_cases.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

constexpr int kTolerance = 1;  // per channel, in 1/255 steps (see above)

struct Comparison {
    int max_difference = 0;
    size_t channels_over = 0;  // colour channels differing by more than kTolerance
};

Comparison compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, std::vector<uint8_t>& diff) {
    Comparison c;
    diff.assign(a.size(), 255);
    for (size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;  // alpha is always opaque
        const int d = std::abs(int(a[i]) - int(b[i]));
        c.max_difference = std::max(c.max_difference, d);
        c.channels_over += d > kTolerance;
        diff[i] = static_cast<uint8_t>(std::min(255, d * 16));
    }
    return c;
}

class GoldenTest : public VulkanTest {
protected:
    void expect_golden(const std::string& name) {
        const GoldenCase& golden = golden_case(name);
        if (!golden.scene_file.empty() && !std::filesystem::exists(golden.scene_file))
            GTEST_SKIP() << "skipped: ../shared/data not found (" << golden.scene_file << ")";
        const StereoImages images = render_golden(ctx(), golden);
        for (int eye = 0; eye < 2; ++eye) {
            const auto file = golden_file(name, eye);
            ASSERT_TRUE(std::filesystem::exists(file)) << file << " missing (scripts/update-goldens.sh writes it)";
            const TextureImage expected = load_image_rgba8(file);
            ASSERT_EQ(expected.width, images.panel_width);
            ASSERT_EQ(expected.height, images.panel_height);
            std::vector<uint8_t> diff;
            const Comparison c = compare(images.panel[eye], expected.rgba8, diff);
            RecordProperty(std::string(eye_name(eye)) + "_max_difference", c.max_difference);
            EXPECT_LE(c.max_difference, kTolerance)
                << name << " " << eye_name(eye) << ": max " << c.max_difference << "/255, " << c.channels_over
                << " channels over " << kTolerance << "/255";
            if (c.max_difference > kTolerance) {
                std::filesystem::create_directories("test-output");
                const std::string stem = "test-output/golden_" + name + "_" + eye_name(eye);
                write_png_rgba8(stem + "_rendered.png", images.panel_width, images.panel_height,
                                images.panel[eye].data());
                write_png_rgba8(stem + "_diff.png", images.panel_width, images.panel_height, diff.data());
            }
        }
    }
};

TEST_F(GoldenTest, DefaultScene) { expect_golden("default"); }
TEST_F(GoldenTest, KhronosBoxTextured) { expect_golden("BoxTextured"); }
TEST_F(GoldenTest, KhronosAlphaBlendModes) { expect_golden("AlphaBlendModeTest"); }

}  // namespace
}  // namespace parallax::testing
