// Golden-image regression: the default scene and two Khronos sample models rendered on
// the default device must match the committed panel images in tests/golden/. Tolerance:
// max per-channel difference ≤ 12/255, at most 0.5% of channels differing by more than
// 3/255, and PSNR ≥ 38 dB. On failure the rendered and diff images are written to
// <build>/test-output/. PARALLAX_UPDATE_GOLDEN=1 rewrites the goldens (then look at them).
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "render/image/image_io.hpp"
#include "render/scene/scene_loader.hpp"
#include "runtime/scene_setup.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

const std::filesystem::path kGoldenDir = std::filesystem::path(PARALLAX_SOURCE_DIR) / "tests" / "golden";
const std::filesystem::path kKhronos = std::filesystem::path(PARALLAX_SHARED_DATA) / "gltf" / "khronos";

struct Comparison {
    int max_difference = 0;
    double failing_fraction = 0.0;
    double psnr_db = 0.0;
};

Comparison compare(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, std::vector<uint8_t>& diff) {
    Comparison c;
    double squared = 0.0;
    size_t failing = 0, channels = 0;
    diff.assign(a.size(), 255);
    for (size_t i = 0; i < a.size(); ++i) {
        if (i % 4 == 3) continue;  // alpha is always opaque
        const int d = std::abs(int(a[i]) - int(b[i]));
        c.max_difference = std::max(c.max_difference, d);
        failing += d > 3;
        squared += double(d) * d;
        ++channels;
        diff[i] = static_cast<uint8_t>(std::min(255, d * 16));
    }
    c.failing_fraction = channels ? double(failing) / channels : 1.0;
    const double mse = channels ? squared / channels : 0.0;
    c.psnr_db = mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : 99.0;
    return c;
}

class GoldenTest : public VulkanTest {
protected:
    void expect_golden(const std::string& name, Scene scene, const std::string& scene_path) {
        HmdProfile hmd = resolve_hmd(default_hmd_name());
        hmd.eye_resolution = {216, 240};  // one fifth of the panel: small files, same optics
        light_if_unlit(scene, scene_path);
        const Pose head = initial_pose(scene, hmd, scene_path, std::nullopt);
        RendererOptions options;
        options.stereo = StereoMode::TwoPass;  // exact on every device (multiview_probe.hpp)
        const StereoImages images = render_once(ctx(), hmd, scene, head, options);
        const char* eyes[2] = {"left", "right"};
        for (int eye = 0; eye < 2; ++eye) {
            const auto golden = kGoldenDir / (name + "_" + eyes[eye] + ".png");
            if (std::getenv("PARALLAX_UPDATE_GOLDEN")) {
                write_png_rgba8(golden, images.panel_width, images.panel_height, images.panel[eye].data());
                continue;
            }
            ASSERT_TRUE(std::filesystem::exists(golden)) << golden << " missing (PARALLAX_UPDATE_GOLDEN=1 makes it)";
            const TextureImage expected = load_image_rgba8(golden);
            ASSERT_EQ(expected.width, images.panel_width);
            ASSERT_EQ(expected.height, images.panel_height);
            std::vector<uint8_t> diff;
            const Comparison c = compare(images.panel[eye], expected.rgba8, diff);
            const bool ok = c.max_difference <= 12 && c.failing_fraction <= 0.005 && c.psnr_db >= 38.0;
            EXPECT_TRUE(ok) << name << " " << eyes[eye] << ": max " << c.max_difference << "/255, "
                            << 100.0 * c.failing_fraction << "% channels > 3/255, PSNR " << c.psnr_db << " dB";
            if (!ok) {
                std::filesystem::create_directories("test-output");
                const std::string stem = "test-output/golden_" + name + "_" + eyes[eye];
                write_png_rgba8(stem + "_rendered.png", images.panel_width, images.panel_height,
                                images.panel[eye].data());
                write_png_rgba8(stem + "_diff.png", images.panel_width, images.panel_height, diff.data());
            }
        }
    }
    void expect_khronos_golden(const std::string& model) {
        const auto file = kKhronos / model / "glTF-Binary" / (model + ".glb");
        if (!std::filesystem::exists(file)) GTEST_SKIP() << "skipped: ../shared/data not found (" << file << ")";
        expect_golden(model, load_scene(file), file.string());
    }
};

TEST_F(GoldenTest, DefaultScene) { expect_golden("default", make_default_scene(), ""); }
TEST_F(GoldenTest, KhronosBoxTextured) { expect_khronos_golden("BoxTextured"); }
TEST_F(GoldenTest, KhronosAlphaBlendModes) { expect_khronos_golden("AlphaBlendModeTest"); }

}  // namespace
}  // namespace parallax::testing
