// Inputs the fuzzers (tests/fuzz, docs/testing.md) found that crashed, hung or allocated
// without bound, and the memory bombs the loaders refuse before allocating. Each must end in
// one clean InputError naming the file, from the check that guards it (the message says
// which), not from whatever a library happens to throw after the damage.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <set>
#include <string>

#include "render/hmd/hmd_profile.hpp"
#include "render/image/image_io.hpp"
#include "render/scene/scene_loader.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
const fs::path kRegressions = fs::path(PARALLAX_SOURCE_DIR) / "tests/fuzz/regressions";

// The message of the InputError `load` throws for `file`; fails the test on anything else.
std::string input_error_of(const std::function<void()>& load) {
    try {
        load();
    } catch (const InputError& e) {
        return e.what();
    }
    ADD_FAILURE() << "accepted";
    return "";
}

void expect_clean_error(const fs::path& file, const std::function<void(const fs::path&)>& load,
                        const std::string& fragment) {
    SCOPED_TRACE(file.filename().string());
    const std::string message = input_error_of([&] { load(file); });
    // Scene files name themselves by file name, the other loaders by the path as given.
    const bool named = message.rfind(file.string() + ": ", 0) == 0 || message.rfind(file.filename().string() + ": ", 0) == 0;
    EXPECT_TRUE(named) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

struct Regression {
    const char* file;
    const char* fragment;  // from the check that must catch it
};

// fuzz_hdr_image finds (load_hdr_image).
const Regression kHdrRegressions[] = {
    // stb_image looped forever on the zero-length runs a truncated RLE scanline reads as.
    {"radiance_truncated_rle_hang.hdr", "file ends inside the pixel data"},
    // OpenEXR allocated an unknown-type attribute at its declared 1.2 GB.
    {"exr_attribute_size_bomb.exr", "bytes, the file has"},
    // A float attribute declared 0 bytes; OpenEXR read 4 and parsed the rest of the header
    // from the wrong place, into a 1.2 GB allocation.
    {"exr_fixed_attribute_wrong_size.exr", "of type float declares 0 bytes, the type has 4"},
    // OpenEXR sized its line buffer from a data window 2^28 pixels wide: 1.6 GB on opening.
    {"exr_wide_data_window.exr", "image too large"},
};

TEST(FuzzRegressions, EveryFoundInputIsOneCleanErrorFromItsCheck) {
    for (const Regression& r : kHdrRegressions) expect_clean_error(kRegressions / r.file, load_hdr_image, r.fragment);
}

// fuzz_texture finds (decode_image_rgba8, the glTF texture path).
constexpr const char* kTextureRegression = "texture_pgm_16bit_overread.pgm";
TEST(FuzzRegressions, ATextureThatIsNeitherPngNorJpegIsRefusedBeforeStbReadsIt) {
    // "P5 3555 53 533" and 2 bytes of pixels: Debian's libstb read past the buffer (SEGV
    // under ASan) decoding it as a 16-bit PGM.
    expect_clean_error(kRegressions / kTextureRegression, [](const fs::path& f) { load_image_rgba8(f); },
                       "not a PNG or JPEG image");
}

// fuzz_gltf finds (load_gltf).
constexpr const char* kGltfRegression = "gltf_png_chunk_length_bomb.glb";
TEST(FuzzRegressions, APngChunkLongerThanItsImageIsRefusedBeforeStbAllocatesIt) {
    // Image 4 (bufferView 11, 129 bytes): a PNG whose IDAT chunk claims 1,459,617,804 bytes;
    // Debian's libstb grew its buffer to that before reading (1.46 GB malloc, over the
    // fuzzer's 1 GiB cap). The other seven images are well formed.
    expect_clean_error(kRegressions / kGltfRegression, load_gltf, "claims 1459617804 bytes, the image has");
}

// fuzz_hmd_profile finds (load_hmd_profile; strict::parse serves scene files and glTF too).
const Regression kJsonRegressions[] = {
    // "6e6666": nlohmann throws out_of_range (not parse_error) for a number beyond double.
    {"hmd_number_overflow.json", "invalid JSON: number overflow parsing '6e6666'"},
};

TEST(FuzzRegressions, NumberOverflowInJsonIsAnInputError) {
    for (const Regression& r : kJsonRegressions) {
        expect_clean_error(kRegressions / r.file, [](const fs::path& f) { load_hmd_profile(f); }, r.fragment);
    }
}

TEST(FuzzRegressions, EveryCommittedInputIsListedHere) {
    std::set<std::string> listed;
    for (const Regression& r : kHdrRegressions) listed.insert(r.file);
    for (const Regression& r : kJsonRegressions) listed.insert(r.file);
    listed.insert(kTextureRegression);
    listed.insert(kGltfRegression);
    for (const auto& entry : fs::directory_iterator(kRegressions))
        EXPECT_TRUE(listed.count(entry.path().filename().string())) << entry.path() << " has no test";
}

fs::path write_temp(const std::string& name, const std::string& bytes) {
    const fs::path file = fs::temp_directory_path() / ("parallax_bomb_" + std::to_string(::getpid()) + "_" + name);
    std::ofstream(file, std::ios::binary) << bytes;
    return file;
}

TEST(MemoryBombs, SparseOnlyAccessorWithAHugeCountIsRefusedBeforeAllocating) {
    // 2^31 VEC3 zeros would be 48 GiB of doubles; the file is 400 bytes.
    const fs::path file = write_temp("sparse.gltf", R"({"asset": {"version": "2.0"},
      "accessors": [{"componentType": 5126, "count": 2147483648, "type": "VEC3",
                     "sparse": {"count": 1, "indices": {"bufferView": 0, "componentType": 5125},
                                "values": {"bufferView": 0}}}],
      "bufferViews": [{"buffer": 0, "byteLength": 12}],
      "buffers": [{"byteLength": 12, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAA"}]})");
    expect_clean_error(file, load_gltf, "accessor without bufferView has 2147483648 elements");
    fs::remove(file);
}

TEST(MemoryBombs, DeeplyNestedJsonIsRefusedBeforeParsing) {
    const std::string deep = std::string(100000, '[') + std::string(100000, ']');
    const fs::path gltf = write_temp("deep.gltf", R"({"asset": {"version": "2.0"}, "extras": )" + deep + "}");
    expect_clean_error(gltf, load_gltf, "nested 100001 levels deep (limit 64)");
    fs::remove(gltf);
    const fs::path scene = write_temp("deep.json", R"({"effects": {"x": )" + deep + "}}");
    expect_clean_error(scene, load_scene_file, "nested 100002 levels deep");
    fs::remove(scene);
    // Brackets inside strings are text, not nesting.
    const fs::path quoted = write_temp("quoted.gltf", R"({"asset": {"version": "2.0", "generator": ")" +
                                                          std::string(1000, '[') + R"("}})");
    try {
        load_gltf(quoted);
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).find("nested"), std::string::npos) << e.what();
    }
    fs::remove(quoted);
}

TEST(MemoryBombs, APngCutShortOfItsIendChunkIsRefused) {
    const fs::path whole = fs::temp_directory_path() / ("parallax_bomb_" + std::to_string(::getpid()) + "_whole.png");
    const uint8_t pixels[4 * 4 * 4] = {};
    write_png_rgba8(whole, 4, 4, pixels);
    EXPECT_EQ(load_image_rgba8(whole).width, 4u);  // the check passes a well-formed PNG
    std::ifstream in(whole, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const fs::path cut = write_temp("cut.png", bytes.substr(0, bytes.size() - 12));  // IEND is the last 12
    expect_clean_error(cut, [](const fs::path& f) { load_image_rgba8(f); }, "before its IEND chunk");
    fs::remove(whole);
    fs::remove(cut);
}

TEST(MemoryBombs, ImageHeaderClaimingMorePixelsThanTheFileHoldsIsRefused) {
    // 16384 x 4096 float RGBA is 1 GiB; the file has a header and 64 bytes.
    const fs::path hdr = write_temp("claim.hdr", "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4096 +X 16384\n" +
                                                     std::string(64, '\x80'));
    expect_clean_error(hdr, load_hdr_image, "header claims 16384x4096 pixels, more than its");
    fs::remove(hdr);
}

}  // namespace
}  // namespace parallax
