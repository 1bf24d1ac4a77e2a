// `parallax render` end to end, as a user runs it: the real binary with validation on
// (PARALLAX_VALIDATION=1: any message makes it exit 1). Bad input exits 2 with one line
// naming the file; nothing is left half-written.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli_testing.hpp"
#include "tests/exr_testing.hpp"

namespace {

namespace fs = std::filesystem;
const fs::path kShared = PARALLAX_SHARED_DATA;

using parallax::testing::CliRun;
using parallax::testing::slurp;

class CliTest : public ::testing::Test {
protected:
    void SetUp() override {
        dir_ = fs::temp_directory_path() / ("parallax_cli_" + std::to_string(::getpid()) + "_" +
                                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
        fs::remove_all(dir_);
        fs::create_directories(dir_);
        // A 64×64-per-eye headset keeps each render to a fraction of a second.
        std::ofstream(dir_ / "tiny.json") << R"({"name": "tiny", "refresh_hz": 90, "eye_resolution": [64, 64],
            "ipd_m": 0.063, "fov": {"left": {"angle_left": -0.9, "angle_right": 0.75, "angle_up": 0.85, "angle_down": -0.9},
            "right": {"angle_left": -0.75, "angle_right": 0.9, "angle_up": 0.85, "angle_down": -0.9}},
            "distortion": {"k1": 0.22, "k2": 0.24, "chroma": [0.994, 1.0, 1.012]}, "photon_latency_ms": 2.0})";
    }
    void TearDown() override { fs::remove_all(dir_); }

    CliRun parallax(const std::string& args) { return ::parallax::testing::run_parallax(args, dir_); }
    CliRun render(const std::string& scene, const std::string& extra = "") {
        return parallax("render --hmd " + (dir_ / "tiny.json").string() + " --out " + (dir_ / "out").string() +
                        (scene.empty() ? "" : " --scene '" + scene + "'") + " " + extra);
    }
    fs::path dir_;
};

int lines(const std::string& text) { return parallax::testing::line_count(text); }

TEST_F(CliTest, SceneWithoutEnvironmentDoesNoImageBasedLighting) {
    std::ofstream(dir_ / "lights.json") << R"({"lights": [{"type": "directional", "direction": [0, -1, 0]}]})";
    const CliRun run = render((dir_ / "lights.json").string(), "--report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["setup"], nlohmann::json::array());
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "lens_mesh"}));
}

TEST_F(CliTest, DefaultRenderWritesBothEyesHdrAndReport) {
    const CliRun run = render("", "--hdr --report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const char* f : {"left.png", "right.png", "left.exr", "right.exr"}) EXPECT_TRUE(fs::exists(dir_ / "out" / f)) << f;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "composite", "lens_mesh"}));
    EXPECT_EQ(report["distortion"], "mesh");
    EXPECT_EQ(report["lens_mesh_cells"], 64);
    EXPECT_TRUE(report["pass_gpu_ms"].contains("forward"));
    EXPECT_GT(report["pass_gpu_ms"]["forward"].get<double>(), 0.0);  // the end timestamp is after the begin
    // The default scene's sky is an environment: its lighting was precomputed (or cached).
    ASSERT_EQ(report["setup"].size(), 1u);
    EXPECT_EQ(report["setup"][0]["step"], "ibl");
    EXPECT_NE(run.out.find("left.png"), std::string::npos) << "prints where the images went";
}

TEST_F(CliTest, NoDistortionIsReportedAsItsOwnPass) {
    const CliRun run = render("", "--no-distortion --report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "panel_resample"}));
    EXPECT_EQ(report["distortion"], "off");
}

TEST_F(CliTest, DistortionPerPixelRunsTheReferencePass) {
    const CliRun run = render("", "--distortion per-pixel --report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "distortion"}));
    EXPECT_EQ(report["distortion"], "per-pixel");
    EXPECT_TRUE(report["lens_mesh_cells"].is_null());
}

TEST_F(CliTest, UnknownDistortionExitsTwoWithOneLineAndWritesNothing) {
    const CliRun run = render("", "--distortion barrel --report " + (dir_ / "report.json").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("--distortion"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "report.json"));
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
}

TEST_F(CliTest, HmdShowLensMeshPrintsTheErrorPerDensity) {
    const CliRun run = parallax("hmd show vive-90 --lens-mesh");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["default_cells"], 64);
    ASSERT_GE(report["densities"].size(), 4u);
    for (const auto& d : report["densities"]) {
        ASSERT_EQ(d["max_px"].size(), 3u);
        const double worst = std::max({d["max_px"][0].get<double>(), d["max_px"][1].get<double>(),
                                       d["max_px"][2].get<double>()});
        EXPECT_EQ(d["within_limit"].get<bool>(), worst <= 0.1) << d.dump();
        EXPECT_EQ(d["uncovered_lit_pixels"], 0) << d.dump();
    }
}

TEST_F(CliTest, HmdShowDensityWritesThePngAndRefusesABadScale) {
    const CliRun run = parallax("hmd show vive-90 --density " + (dir_ / "density.png").string() + " --scale 0.5");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(fs::exists(dir_ / "density.png"));
    // At scale 0.5 the optical axis gets 1/0.25 panel pixels per render pixel (chroma 1 in green).
    EXPECT_NE(run.out.find("left eye: panel pixels per render pixel max 4.000"), std::string::npos) << run.out;
    const CliRun bad = parallax("hmd show vive-90 --density " + (dir_ / "bad.png").string() + " --scale 0");
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_NE(bad.err.find("--scale: expected a render scale in (0, 4]"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir_ / "bad.png"));
}

TEST_F(CliTest, MissingSceneFileExitsTwoWithOneLineAndWritesNothing) {
    const CliRun run = render((dir_ / "nope.glb").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("nope.glb"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
}

TEST_F(CliTest, MalformedCubeMapExitsTwoWithOneLineNamingIt) {
    // envmap=cube, but 8 x 40 is not six stacked squares (docs/formats.md).
    parallax::testing::write_envmap_exr(dir_ / "cube.exr", 8, 40, Imf::ENVMAP_CUBE);
    std::ofstream(dir_ / "cube.json") << R"({"environment": {"map": "cube.exr"}})";
    const CliRun run = render((dir_ / "cube.json").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find((dir_ / "cube.exr").string()), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
}

TEST_F(CliTest, UnknownEffectFieldExitsTwoWithOneLineNamingFileAndField) {
    std::ofstream(dir_ / "fx.json") << R"({"background": [0.2, 0.2, 0.2], "effects": {"tonemap": {"kee": 0.18}}})";
    const CliRun run = render((dir_ / "fx.json").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("fx.json: effects.tonemap.kee: unknown field"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
}

// With tone mapping the report carries the one exposure of both eyes (a first frame:
// adapted = metered), and --hdr writes the linear image that enters tone mapping.
TEST_F(CliTest, ToneMappedRenderReportsTheExposure) {
    std::ofstream(dir_ / "fx.json") << R"({"background": [0.5, 0.5, 0.5], "effects": {"tonemap": {}}})";
    const CliRun run = render((dir_ / "fx.json").string(), "--hdr --report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "luminance", "exposure", "composite", "lens_mesh"}));
    const double metered = report["exposure"]["frame_luminance"].get<double>();
    EXPECT_NEAR(metered, 0.5 * 0.998 / 0.176, 1e-3);  // the grey background's XYZ Y
    EXPECT_EQ(report["exposure"]["adapted_luminance"].get<double>(), metered);
    EXPECT_TRUE(fs::exists(dir_ / "out" / "left.exr"));
}

TEST_F(CliTest, BadPoseAndScaleExitTwo) {
    EXPECT_EQ(render("", "--pose 0,1,2").exit_code, 2);
    EXPECT_EQ(render("", "--pose 0,1.6,0,0,0,0,2").exit_code, 2);
    EXPECT_EQ(render("", "--pose 0,nan,0,0,0,0,1").exit_code, 2);
    EXPECT_EQ(render("", "--scale 0").exit_code, 2);
    EXPECT_EQ(render("", "--stereo sideways").exit_code, 2);
}

TEST_F(CliTest, HeadsetProfileErrorsNameTheFile) {
    std::ofstream(dir_ / "bad.json") << R"({"name": "x", "refresh_hz": "fast"})";
    const CliRun run = parallax("render --hmd " + (dir_ / "bad.json").string() + " --out " + (dir_ / "out").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("bad.json"), std::string::npos) << run.err;
    EXPECT_EQ(parallax("render --hmd no-such-headset").exit_code, 2);
}

TEST_F(CliTest, HmdListAndShow) {
    const CliRun list = parallax("hmd list");
    ASSERT_EQ(list.exit_code, 0);
    EXPECT_GE(lines(list.out), 3);
    const CliRun show = parallax("hmd show vive-90");
    ASSERT_EQ(show.exit_code, 0);
    EXPECT_EQ(nlohmann::json::parse(show.out)["refresh_hz"], 90);
}

// Every file of the glTF-Validator's malformed set: exit 2 with one line when the
// validator counts errors, a render when it counts none; never a crash.
TEST_F(CliTest, MalformedValidatorFiles) {
    const fs::path folder = kShared / "gltf" / "malformed_validator";
    if (!fs::exists(folder)) GTEST_SKIP() << "skipped: ../shared/data not found";
    int checked = 0;
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        const fs::path file = entry.path();
        if (file.extension() != ".gltf" && file.extension() != ".glb") continue;
        const auto report = nlohmann::json::parse(slurp(file.string() + ".report.json"));
        const int errors = report["issues"]["numErrors"];
        const CliRun run = render(file.string());
        if (errors > 0) {
            EXPECT_EQ(run.exit_code, 2) << file << ": " << run.err;
            EXPECT_EQ(lines(run.err), 1) << file << ": " << run.err;
            EXPECT_NE(run.err.find(file.filename().string()), std::string::npos) << run.err;
        } else {
            EXPECT_EQ(run.exit_code, 0) << file << ": " << run.err;
        }
        ++checked;
    }
    EXPECT_GT(checked, 40);
}

}  // namespace

// Anti-aliasing from the scene file and --msaa: the report says what ran; a count the
// device lacks is one line naming the counts it has, exit 2, nothing written.
TEST_F(CliTest, MsaaAndThePostFilterAreReported) {
    std::ofstream(dir_ / "aa.json") << R"({"background": [0.2, 0.2, 0.2],
        "antialiasing": {"msaa": 1, "alpha_to_coverage": true, "specular": false, "post": "fxaa"}})";
    const CliRun run = render((dir_ / "aa.json").string(), "--msaa 4 --report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "composite", "fxaa", "lens_mesh"}));
    const auto& aa = report["antialiasing"];
    EXPECT_EQ(aa["msaa"], 4) << "--msaa replaces the scene's count";
    EXPECT_EQ(aa["multisampled_passes"], (nlohmann::json{"forward"}));
    EXPECT_TRUE(aa["depth_resolve"] == "sample_zero" || aa["depth_resolve"] == "max") << aa;
    EXPECT_EQ(aa["specular"], false);
    EXPECT_EQ(aa["post"], "fxaa");
    EXPECT_EQ(aa["alpha_to_coverage"], false) << "no masked material in the scene";
}

TEST_F(CliTest, MsaaCountTheDeviceLacksExitsTwoNamingTheSupportedCounts) {
    const CliRun run = render("", "--msaa 3 --report " + (dir_ / "report.json").string());
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_NE(run.err.find("--msaa 3"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("supports only 1"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir_ / "report.json"));
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
    std::ofstream(dir_ / "aa.json") << R"({"antialiasing": {"msaa": 6}})";
    const CliRun file = render((dir_ / "aa.json").string());
    EXPECT_EQ(file.exit_code, 2);
    EXPECT_NE(file.err.find("aa.json: antialiasing.msaa: expected a power of two"), std::string::npos) << file.err;
    std::ofstream(dir_ / "aa.json") << R"({"antialiasing": {"post": "taa"}})";
    EXPECT_EQ(render((dir_ / "aa.json").string()).exit_code, 2);
    std::ofstream(dir_ / "aa.json") << R"({"antialiasing": {"msaa": 4, "temporal": true}})";
    const CliRun unknown = render((dir_ / "aa.json").string());
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_NE(unknown.err.find("antialiasing.temporal: unknown field"), std::string::npos) << unknown.err;
}

// Foveation from the scene file and --foveation (docs/rendering.md, "Foveated rendering"):
// the report says what ran and how many pixels each eye shaded; bad input is one line
// naming the file or flag, exit 2, nothing written.
TEST_F(CliTest, FoveationIsReportedWithTheShadedPixelsPerEye) {
    std::ofstream(dir_ / "fov.json") << R"({"background": [0.2, 0.2, 0.2],
        "foveation": {"inset": 0.5, "periphery_scale": 0.5, "blend": 0.1}})";
    const CliRun run = render((dir_ / "fov.json").string(), "--report " + (dir_ / "report.json").string());
    ASSERT_EQ(run.exit_code, 0) << run.err;
    auto report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "forward_inset", "composite", "composite_inset", "lens_mesh"}));
    const auto& f = report["foveation"];
    EXPECT_EQ(f["mode"], "fixed");
    EXPECT_EQ(f["full_resolution_pixels_per_eye"], 64 * 64);
    ASSERT_EQ(f["eyes"].size(), 2u);
    for (const auto& eye : f["eyes"]) {
        EXPECT_EQ(eye["shaded_pixels"]["periphery"], 32 * 32) << eye;
        EXPECT_EQ(eye["shaded_pixels"]["centre"], 32 * 32) << eye;
        EXPECT_EQ(eye["shaded_pixels"]["total"], 2 * 32 * 32) << eye;
        EXPECT_EQ(eye["centre"]["width"], 32);
        EXPECT_EQ(eye["centre"]["height"], 32);
    }
    const CliRun off = render((dir_ / "fov.json").string(), "--foveation off --report " + (dir_ / "report.json").string());
    ASSERT_EQ(off.exit_code, 0) << off.err;
    report = nlohmann::json::parse(slurp(dir_ / "report.json"));
    EXPECT_EQ(report["foveation"]["mode"], "off");
    EXPECT_EQ(report["foveation"]["eyes"][0]["shaded_pixels"]["total"], 64 * 64);
    EXPECT_EQ(report["passes"], (nlohmann::json{"forward", "lens_mesh"}));
    const CliRun fixed = render("", "--foveation fixed --report " + (dir_ / "report.json").string());
    ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir_ / "report.json"))["foveation"]["inset"], 0.5) << "the defaults";
}

TEST_F(CliTest, FoveationBadInputExitsTwoWithOneLine) {
    const CliRun flag = render("", "--foveation dynamic --report " + (dir_ / "report.json").string());
    EXPECT_EQ(flag.exit_code, 2);
    EXPECT_EQ(lines(flag.err), 1) << flag.err;
    EXPECT_NE(flag.err.find("--foveation: expected off or fixed"), std::string::npos) << flag.err;
    EXPECT_FALSE(fs::exists(dir_ / "report.json"));
    std::ofstream(dir_ / "fov.json") << R"({"foveation": {"inset": 0.5, "shape": "round"}})";
    const CliRun unknown = render((dir_ / "fov.json").string());
    EXPECT_EQ(unknown.exit_code, 2);
    EXPECT_EQ(lines(unknown.err), 1) << unknown.err;
    EXPECT_NE(unknown.err.find("fov.json: foveation.shape: unknown field"), std::string::npos) << unknown.err;
    std::ofstream(dir_ / "fov.json") << R"({"foveation": {"periphery_scale": 0}})";
    const CliRun zero = render((dir_ / "fov.json").string());
    EXPECT_EQ(zero.exit_code, 2);
    EXPECT_NE(zero.err.find("fov.json: foveation.periphery_scale"), std::string::npos) << zero.err;
    std::ofstream(dir_ / "fov.json") << R"({"foveation": {}})";
    const CliRun per_pixel = render((dir_ / "fov.json").string(), "--foveation fixed --distortion per-pixel");
    EXPECT_EQ(per_pixel.exit_code, 2);
    EXPECT_FALSE(fs::exists(dir_ / "out" / "left.png"));
}
