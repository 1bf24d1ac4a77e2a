// Image IO: PNG and EXR round trips, the OpenEXR edge-case images, damaged files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "render/image/image_io.hpp"
#include "base/input_error.hpp"
#include "tests/exr_testing.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

const fs::path kHdr = fs::path(PARALLAX_SHARED_DATA) / "hdr";

#define REQUIRE_SHARED_DATA() \
    if (!fs::exists(PARALLAX_SHARED_DATA)) GTEST_SKIP() << "skipped: ../shared/data not found"

fs::path temp_dir() {
    const fs::path dir = fs::temp_directory_path() /
                         ("parallax_image_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir);
    return dir;
}

void expect_clean(const HdrImage& image) {
    ASSERT_EQ(image.rgba.size(), size_t(image.width) * image.height * 4);
    for (float v : image.rgba) {
        ASSERT_TRUE(std::isfinite(v));
        ASSERT_GE(v, 0.0f);
        ASSERT_LE(v, 65504.0f);
    }
}

TEST(ImageIo, PngRoundTrip) {
    const uint32_t w = 7, h = 5;
    std::vector<uint8_t> rgba(w * h * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = uint8_t(i * 37 % 256);
    const fs::path file = temp_dir() / "round.png";
    write_png_rgba8(file, w, h, rgba.data());
    for (const auto& entry : fs::directory_iterator(file.parent_path()))
        EXPECT_EQ(entry.path().string().find(".tmp"), std::string::npos) << entry.path() << " left behind";
    const TextureImage back = load_image_rgba8(file);
    EXPECT_EQ(back.width, w);
    EXPECT_EQ(back.height, h);
    EXPECT_EQ(back.rgba8, rgba);
}

TEST(ImageIo, ExrRoundTripIsExactFloat) {
    const uint32_t w = 6, h = 3;
    std::vector<float> rgba(w * h * 4);
    for (size_t i = 0; i < rgba.size(); ++i) rgba[i] = float(i) * 0.1234567f;
    const fs::path file = temp_dir() / "round.exr";
    write_exr_rgb(file, w, h, rgba.data());
    const HdrImage back = read_exr_raw(file);
    ASSERT_EQ(back.width, w);
    ASSERT_EQ(back.height, h);
    for (size_t p = 0; p < w * h; ++p) {
        for (size_t c = 0; c < 3; ++c) EXPECT_EQ(back.rgba[p * 4 + c], rgba[p * 4 + c]);
        EXPECT_EQ(back.rgba[p * 4 + 3], 1.0f);  // no alpha channel written: filled with 1
    }
}

TEST(ImageIo, WriteFailureLeavesNothing) {
    const fs::path file = temp_dir() / "no_such_dir" / "x.png";
    const uint8_t px[4] = {1, 2, 3, 4};
    EXPECT_THROW(write_png_rgba8(file, 1, 1, px), InputError);
    EXPECT_FALSE(fs::exists(file));
}

TEST(ImageIo, SanitizeRules) {
    HdrImage img;
    img.width = 2;
    img.height = 1;
    img.rgba = {NAN, -1.0f, INFINITY, NAN, 1e30f, -INFINITY, 0.5f, 2.0f};
    sanitize_hdr(img);
    EXPECT_EQ(img.rgba, (std::vector<float>{0.0f, 0.0f, 65504.0f, 1.0f, 65504.0f, 0.0f, 0.5f, 1.0f}));
}

TEST(ImageIo, MissingAndWrongFiles) {
    EXPECT_THROW(load_hdr_image("definitely_missing.exr"), InputError);
    const fs::path junk = temp_dir() / "junk.exr";
    std::ofstream(junk) << "not an image at all";
    try {
        load_hdr_image(junk);
        FAIL();
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), junk.string() + ": not an OpenEXR or Radiance .hdr image");
    }
    const fs::path truncated = temp_dir() / "truncated.exr";
    std::ofstream(truncated, std::ios::binary) << std::string("\x76\x2f\x31\x01\x02\x00\x00", 7);
    EXPECT_THROW(load_hdr_image(truncated), InputError);
}

TEST(ImageIo, OpenExrEdgeCasesLoadClean) {
    REQUIRE_SHARED_DATA();
    for (const char* name : {"TestImages/AllHalfValues.exr", "TestImages/BrightRingsNanInf.exr",
                             "TestImages/WideFloatRange.exr", "DisplayWindow/t08.exr",
                             "Beachball/multipart.0001.exr", "MultiView/Fog.exr",
                             "LuminanceChroma/Garden.exr", "MultiResolution/StageEnvLatLong.exr",
                             "MultiResolution/OrientationLatLong.exr"}) {
        SCOPED_TRACE(name);
        const HdrImage img = load_hdr_image(kHdr / "openexr-images" / name);
        EXPECT_GT(img.width, 0u);
        expect_clean(img);
    }
}

TEST(ImageIo, RawReadKeepsNonFiniteValues) {
    REQUIRE_SHARED_DATA();
    const HdrImage raw = read_exr_raw(kHdr / "openexr-images/TestImages/BrightRingsNanInf.exr");
    bool non_finite = false;
    for (float v : raw.rgba) non_finite |= !std::isfinite(v);
    EXPECT_TRUE(non_finite);
}

TEST(ImageIo, LatLongUsesDataWindow) {
    REQUIRE_SHARED_DATA();
    const HdrImage img = load_hdr_image(kHdr / "openexr-images/MultiResolution/StageEnvLatLong.exr");
    EXPECT_EQ(img.width, 1000u);
    EXPECT_EQ(img.height, 500u);
}

TEST(ImageIo, RadianceHdrAndCompressedExr) {
    REQUIRE_SHARED_DATA();
    for (const char* name : {"royal_esplanade_1k.hdr", "venice_sunset_1k.hdr", "spot1Lux.hdr"}) {
        const HdrImage img = load_hdr_image(kHdr / "threejs" / name);
        EXPECT_EQ(img.width, 1024u);
        EXPECT_EQ(img.height, 512u);
        expect_clean(img);
    }
    for (const char* name : {"piz_compressed.exr", "uncompressed.exr"}) {
        const HdrImage img = load_hdr_image(kHdr / "threejs" / name);
        EXPECT_EQ(img.height, 512u);
        expect_clean(img);
    }
}

TEST(ImageIo, DamagedFilesAreRejected) {
    REQUIRE_SHARED_DATA();
    int count = 0;
    for (const auto& entry : fs::directory_iterator(kHdr / "openexr-images/Damaged")) {
        if (entry.path().extension() == ".rst") continue;
        SCOPED_TRACE(entry.path().filename().string());
        try {
            load_hdr_image(entry.path());
            ADD_FAILURE() << "accepted a damaged file";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(entry.path().string()), std::string::npos);
        }
        ++count;
    }
    EXPECT_GE(count, 3);
}

TEST(ImageIo, EnvmapAttributeSetsTheLayout) {
    REQUIRE_SHARED_DATA();
    const fs::path folder = kHdr / "openexr-images/MultiResolution";
    for (const char* name : {"OrientationCube.exr", "KernerEnvCube.exr"}) {
        SCOPED_TRACE(name);
        const HdrImage img = load_hdr_image(folder / name);
        EXPECT_EQ(img.layout, MapLayout::Cube);
        EXPECT_EQ(img.height, 6 * img.width);
        expect_clean(img);
    }
    EXPECT_EQ(load_hdr_image(folder / "OrientationLatLong.exr").layout, MapLayout::LatLong);
    EXPECT_EQ(load_hdr_image(kHdr / "threejs/spot1Lux.hdr").layout, MapLayout::LatLong);  // no attribute
}

TEST(ImageIo, CubeThatIsNotSixStackedSquaresIsOneLineNamingTheFile) {
    const fs::path good = temp_dir() / "cube_4x24.exr";
    testing::write_envmap_exr(good, 4, 24, Imf::ENVMAP_CUBE);
    EXPECT_EQ(load_hdr_image(good).layout, MapLayout::Cube);
    for (auto [w, h] : {std::pair{8, 40}, {24, 4}, {8, 8}}) {
        const fs::path bad = temp_dir() / ("cube_" + std::to_string(w) + "x" + std::to_string(h) + ".exr");
        testing::write_envmap_exr(bad, w, h, Imf::ENVMAP_CUBE);
        try {
            load_hdr_image(bad);
            ADD_FAILURE() << "accepted a " << w << "x" << h << " cube";
        } catch (const InputError& e) {
            const std::string message = e.what();
            EXPECT_EQ(message.rfind(bad.string() + ": ", 0), 0u) << message;
            EXPECT_NE(message.find("envmap=cube"), std::string::npos) << message;
            EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        }
        fs::remove(bad);
    }
    fs::remove(good);
}

// A multi-part file whose parts include deep data: the first part is read if it is flat,
// otherwise the file is refused; either way cleanly.
TEST(ImageIo, DeepDataFileIsReadOrRefusedCleanly) {
    REQUIRE_SHARED_DATA();
    try {
        expect_clean(load_hdr_image(kHdr / "openexr-images/v2/LowResLeftView/Trunks.exr"));
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("Trunks.exr"), std::string::npos);
    }
}

}  // namespace
}  // namespace parallax
