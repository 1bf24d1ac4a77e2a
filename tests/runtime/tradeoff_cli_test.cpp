// `parallax tradeoff` run as a user would, with validation on: a tiny run of each knob
// (a 64x64 headset, two settings, one frame each) writes a JSON with cost and error per
// setting and a PNG curve; the reference against itself has no error; a scene with nothing
// for the knob is refused with one line and exit 2, writing nothing. No timing thresholds.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/cli_output.hpp"
#include "tests/cli_testing.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::fresh_dir;
using testing::tiny_hmd_file;
using testing::line_count;
using testing::run_parallax;
using testing::slurp;

std::string scene(const char* name) { return (fs::path(PARALLAX_SOURCE_DIR) / "replays/scenes" / name).string(); }

// `parallax tradeoff --knob KNOB` on `scene_file` through `hmd_file` from 1.6 m looking
// ahead, its JSON into dir/t.json: `flags` (frames, scale, settings) before --json, `after`
// after it.
CliRun run_tradeoff(const fs::path& dir, const std::string& scene_file, const fs::path& hmd_file, const std::string& knob,
                    const std::string& flags, const std::string& after = "") {
    return run_parallax("tradeoff --scene '" + scene_file + "' --hmd '" + hmd_file.string() + "' --knob " + knob +
                            " --pose 0,1.6,0,0,0,0,1 " + flags + " --json '" + (dir / "t.json").string() + "'" + after,
                        dir);
}

// The curve's PNG into dir/t.png, for run_tradeoff's `after`.
std::string plot_into(const fs::path& dir) { return " --plot '" + (dir / "t.png").string() + "'"; }

CliRun tiny_run(const fs::path& dir, const std::string& scene_file, const char* knob) {
    return run_tradeoff(dir, scene_file, tiny_hmd_file(dir), knob, "--frames 1 --scale 1 --settings 2", plot_into(dir));
}

// The tiny headset behind a barrel lens (k1 = 0.5): the density falls from the centre.
fs::path barrel_hmd_file(const fs::path& dir) {
    HmdProfile hmd;
    hmd.name = "tiny-barrel";
    hmd.eye_resolution = {64, 64};
    hmd.distortion.k1 = 0.5f;
    const fs::path hmd_file = dir / "barrel.json";
    std::ofstream(hmd_file) << to_json(hmd).dump(2);
    return hmd_file;
}

nlohmann::json read_json(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

bool is_png(const fs::path& file) {
    const std::string bytes = slurp(file);
    return bytes.size() > 8 && std::memcmp(bytes.data(), "\x89PNG\r\n\x1a\n", 8) == 0;
}

void expect_measurement(const nlohmann::json& m) {
    for (const char* key : {"label", "cost_ms", "frame_ms", "rmse", "psnr_db", "visible_fraction", "pass_gpu_ms"})
        EXPECT_TRUE(m.contains(key)) << key << " missing in " << m.dump();
    EXPECT_GT(m["frame_ms"].get<double>(), 0.0);
    EXPECT_GE(m["rmse"].get<double>(), 0.0);
    EXPECT_EQ(m["pixels"].get<int>(), 2 * 64 * 64);
}

// The ladder runs from the cheapest setting toward the reference: on these scenes each step
// is certain to be no worse (a finer map, more samples, more pixels shaded per pixel), so
// the error does not grow from one setting to the next (1 % slack for float noise).
void expect_error_falls_toward_the_reference(const nlohmann::json& settings) {
    for (size_t i = 1; i < settings.size(); ++i)
        EXPECT_LE(settings[i]["rmse"].get<double>(), 1.01 * settings[i - 1]["rmse"].get<double>())
            << settings[i]["label"] << " vs " << settings[i - 1]["label"];
}

void expect_reference_is_exact(const nlohmann::json& reference) {
    EXPECT_EQ(reference["rmse"].get<double>(), 0.0);
    EXPECT_EQ(reference["visible_fraction"].get<double>(), 0.0);
    EXPECT_TRUE(reference["psnr_db"].is_null());  // infinite
}

struct TinyRun {
    fs::path dir;
    CliRun run;
    nlohmann::json json;
};

// tiny_run of `knob` on replays/scenes/`scene_name` in fresh_dir(`dir_name`), into `t`: it
// exits 0 (a fatal failure otherwise: call it in ASSERT_NO_FATAL_FAILURE) and its JSON
// names the knob, with an exact reference.
void tiny_knob_run(const char* dir_name, const char* scene_name, const char* knob, TinyRun& t) {
    t.dir = fresh_dir(dir_name);
    t.run = tiny_run(t.dir, scene(scene_name), knob);
    ASSERT_EQ(t.run.exit_code, 0) << t.run.err;
    t.json = read_json(t.dir / "t.json");
    EXPECT_EQ(t.json["knob"], knob);
    expect_reference_is_exact(t.json["reference"]);
}

TEST(TradeoffCli, TinyShadowRunWritesCostAndErrorPerSettingAndTheSharingRatio) {
    TinyRun t;
    ASSERT_NO_FATAL_FAILURE(tiny_knob_run("tradeoff_cli_shadows", "sun_shadows.json", "shadows", t));
    const nlohmann::json& json = t.json;
    EXPECT_EQ(json["frames_per_setting"], 1);
    EXPECT_EQ(json["reference"]["shadow"]["resolution"], 8192);
    ASSERT_EQ(json["settings"].size(), 2u);
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        EXPECT_TRUE(m["pass_gpu_ms"].contains("shadow"));
        EXPECT_GT(m["rmse"].get<double>(), 0.0);  // a 512² map is not the 8192² reference
    }
    // Toward the reference the error does not grow: 1×1024² with 3×3 PCF is nearer the
    // 4×8192² reference than 1×512² with one tap (sun_shadows.json's edges are all in view).
    expect_error_falls_toward_the_reference(json["settings"]);
    const nlohmann::json& sharing = json["shadow_sharing"];
    EXPECT_TRUE(sharing["per_eye"]["shadow"]["per_eye"].get<bool>());
    EXPECT_GT(sharing["shadow_ms_shared_over_per_eye"].get<double>(), 0.0);
    EXPECT_TRUE(is_png(t.dir / "t.png"));
    EXPECT_NE(t.run.err.find("tradeoff: round 1/1"), std::string::npos) << t.run.err;  // progress on stderr
}

TEST(TradeoffCli, TinyIblRunReportsThePrecomputeAsTheCost) {
    TinyRun t;
    ASSERT_NO_FATAL_FAILURE(tiny_knob_run("tradeoff_cli_ibl", "royal_ibl.json", "ibl", t));
    const nlohmann::json& json = t.json;
    EXPECT_EQ(json["reference"]["ibl"]["prefilter_samples"], 4096);
    ASSERT_EQ(json["settings"].size(), 2u);
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        EXPECT_GT(m["precompute_ms"].get<double>(), 0.0);
        EXPECT_EQ(m["cost_ms"], m["precompute_ms"]);
    }
    // 16 GGX samples per texel are nearer the 4096-sample reference than 8; and the
    // reference's 512× the samples of the cheapest costs more than twice its precompute
    // (a loose ratio in one run: the prefilter is only part of the precompute).
    expect_error_falls_toward_the_reference(json["settings"]);
    EXPECT_GT(json["reference"]["cost_ms"].get<double>(), 2.0 * json["settings"][0]["cost_ms"].get<double>());
    EXPECT_FALSE(json.contains("shadow_sharing"));
    EXPECT_TRUE(is_png(t.dir / "t.png"));
}

TEST(TradeoffCli, TinyShadingRateRunComparesPerVertexWithPerPixel) {
    TinyRun t;
    ASSERT_NO_FATAL_FAILURE(tiny_knob_run("tradeoff_cli_shading_rate", "sun_shadows.json", "shading_rate", t));
    const nlohmann::json& json = t.json;
    EXPECT_TRUE(json["reference"]["per_vertex_beyond_m"].is_null());  // per pixel
    ASSERT_EQ(json["settings"].size(), 2u);
    EXPECT_EQ(json["settings"][0]["per_vertex_beyond_m"], 0.0);  // everything per vertex
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        EXPECT_GT(m["rmse"].get<double>(), 0.0) << m["label"];  // Gouraud really changed pixels
    }
    // Per vertex beyond 2 m is nearer the per-pixel reference than everything per vertex.
    expect_error_falls_toward_the_reference(json["settings"]);
    EXPECT_TRUE(is_png(t.dir / "t.png"));
    // The tiny headset's lens is flat (k1 = k2 = 0, no chroma): every render pixel gets the
    // same panel pixels, so the density-weighted error is the plain one.
    EXPECT_EQ(json["reference"]["density_weighted"]["rmse"].get<double>(), 0.0);
    for (const nlohmann::json& m : json["settings"]) {
        EXPECT_NEAR(m["density_weighted"]["rmse"].get<double>(), m["rmse"].get<double>(), 1e-6 * m["rmse"].get<double>());
        EXPECT_NEAR(m["density_weighted"]["visible_fraction"].get<double>(), m["visible_fraction"].get<double>(), 1e-9);
    }
}

// A barrel lens (k1 = 0.5) gives the image's edge fewer panel pixels than its centre
// (render/lens_density.hpp), so the density-weighted error is another average of the same
// pixel errors: not the plain one (the weighting really applied), and still 0 for the
// reference.
TEST(TradeoffCli, DensityWeightedErrorDiffersFromThePlainOneBehindABarrelLens) {
    const fs::path dir = fresh_dir("tradeoff_cli_density");
    const CliRun run = run_tradeoff(dir, scene("sun_shadows.json"), barrel_hmd_file(dir), "shading_rate",
                                    "--frames 1 --scale 1 --settings 1");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json json = read_json(dir / "t.json");
    EXPECT_EQ(json["reference"]["density_weighted"]["rmse"].get<double>(), 0.0);
    const nlohmann::json& m = json["settings"][0];
    const double plain = m["rmse"].get<double>(), weighted = m["density_weighted"]["rmse"].get<double>();
    EXPECT_GT(plain, 0.0);
    EXPECT_GT(weighted, 0.0);
    EXPECT_GT(std::abs(weighted - plain), 1e-3 * plain) << weighted << " vs " << plain;
}

// The resolution knob renders at the governor's scales below --scale and compares the native
// panels (the render images differ in size): 0.25× and 0.30× of the tiny headset's 64² are
// both blurrier than full size, 0.30× less so; the reference is exact; the panels are
// compared pixel for pixel, so `pixels` is the panel's.
TEST(TradeoffCli, TinyResolutionRunComparesThePanelsOfEveryScale) {
    TinyRun t;
    ASSERT_NO_FATAL_FAILURE(tiny_knob_run("tradeoff_cli_resolution", "sun_shadows.json", "resolution", t));
    const nlohmann::json& json = t.json;
    EXPECT_EQ(json["reference"]["relative_scale"], 1.0);
    ASSERT_EQ(json["settings"].size(), 2u);
    EXPECT_EQ(json["settings"][0]["relative_scale"], 0.25);
    EXPECT_NEAR(json["settings"][1]["relative_scale"].get<double>(), std::exp2(-7.0 / 4.0), 1e-9);
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        EXPECT_GT(m["rmse"].get<double>(), 0.0) << m["label"];
        EXPECT_EQ(m["density_weighted"]["rmse"], m["rmse"]);  // panel pixels: already the panel's view
    }
    expect_error_falls_toward_the_reference(json["settings"]);
    EXPECT_NE(json["error_metric"]["images"].get<std::string>().find("panel"), std::string::npos);
}

// The antialiasing knob over a slow turn, the whole ladder on the tiny headset (1 and 4
// samples on lavapipe): against the 16-spp supersampled frame, 4x MSAA has a smaller error
// along the silhouettes and less shimmer than 1x; costs are ratios to the plain 1x frame;
// the display images are compared at render resolution.
TEST(TradeoffCli, AntialiasingRunMeasuresSilhouettesAndShimmerAgainstASupersampledFrame) {
    const fs::path dir = fresh_dir("tradeoff_cli_antialiasing");
    const CliRun run = run_tradeoff(dir, scene("sun_shadows.json"), tiny_hmd_file(dir), "antialiasing",
                                    "--frames 2 --scale 1", plot_into(dir));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_TRUE(is_png(dir / "t.png"));
    const nlohmann::json json = read_json(dir / "t.json");
    EXPECT_EQ(json["knob"], "antialiasing");
    expect_reference_is_exact(json["reference"]);
    EXPECT_EQ(json["reference"]["antialiasing"]["samples_per_pixel"], 16);
    EXPECT_NE(json["error_metric"]["images"].get<std::string>().find("display"), std::string::npos);
    const nlohmann::json& settings = json["settings"];
    ASSERT_GE(settings.size(), 6u);
    const nlohmann::json *plain = nullptr, *msaa4 = nullptr;
    for (const nlohmann::json& m : settings) {
        expect_measurement(m);
        const nlohmann::json& a = m["antialiasing"];
        if (a["msaa"] == 1 && a["specular"] == false && a["post"] == "none") plain = &m;
        if (a["msaa"] == 4 && a["specular"] == false && a["post"] == "none") msaa4 = &m;
        EXPECT_GT(m["silhouette"]["pixels"].get<int>(), 0) << m["label"];
        EXPECT_EQ(m["shimmer"]["pixels"].get<int>(), 2 * 2 * 64 * 64) << m["label"];  // two frame pairs, both eyes
        EXPECT_GT(m["shimmer"]["still_pixels"].get<int>(), 0) << m["label"];
        EXPECT_GT(m["cost_over_no_antialiasing"].get<double>(), 0.0) << m["label"];
    }
    ASSERT_TRUE(plain && msaa4);
    EXPECT_EQ((*plain)["cost_over_no_antialiasing"], 1.0);
    EXPECT_GT((*plain)["silhouette"]["rmse"].get<double>(), 0.0);
    EXPECT_LT((*msaa4)["silhouette"]["rmse"].get<double>(), 0.7 * (*plain)["silhouette"]["rmse"].get<double>());
    EXPECT_LT((*msaa4)["shimmer"]["rms"].get<double>(), (*plain)["shimmer"]["rms"].get<double>());
    EXPECT_LT((*msaa4)["rmse"].get<double>(), (*plain)["rmse"].get<double>());
}

// The foveation knob: inset × periphery points and the uniform scales, every panel compared
// with the full-resolution frame's; the density-weighted error (each panel pixel once) and
// the unweighted one (each weighed by the render pixels behind it) differ, the periphery's
// errors weighing more in the unweighted one (the lens squeezes it); each foveated point is
// set against the uniform curve at its cost.
TEST(TradeoffCli, TinyFoveationRunSetsInsetsAgainstUniformScales) {
    const fs::path dir = fresh_dir("tradeoff_cli_foveation");
    const CliRun run = run_tradeoff(dir, scene("sun_shadows.json"), barrel_hmd_file(dir), "foveation",
                                    "--frames 1 --scale 1", plot_into(dir));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json json = read_json(dir / "t.json");
    EXPECT_EQ(json["knob"], "foveation");
    expect_reference_is_exact(json["reference"]);
    EXPECT_TRUE(json["reference"]["foveation"].is_null());
    int foveated = 0, uniform = 0;
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        if (m["foveation"].is_null()) {
            ++uniform;
            continue;
        }
        ++foveated;
        const double weighted = m["density_weighted"]["rmse"].get<double>(), plain = m["rmse"].get<double>();
        EXPECT_GT(weighted, 0.0) << m["label"];
        EXPECT_LT(weighted, plain) << m["label"] << ": the periphery's errors should weigh more unweighted";
        EXPECT_GT(m["pass_gpu_ms"].count("forward_inset"), 0u) << m["label"];
    }
    EXPECT_EQ(foveated, 9);
    EXPECT_EQ(uniform, 8);
    ASSERT_EQ(json["same_cost_comparison"].size(), 9u);
    EXPECT_TRUE(is_png(dir / "t.png"));
}

void expect_refused(const fs::path& dir, const CliRun& run, const std::string& message) {
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_EQ(line_count(run.err), 1) << run.err;
    EXPECT_NE(run.err.find(message), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(dir / "t.json"));
    EXPECT_FALSE(fs::exists(dir / "t.png"));
}

// --curve puts the knob's governor curve into a curves file (runtime/governor_curves.hpp):
// per governor level (0 the reference) the whole frame's GPU time over level 0's and the
// native-panel error, which is what the tradeoff JSON says of each setting; a second knob
// joins the same file. Knobs the governor does not have, and part of a ladder, are refused.
TEST(TradeoffCli, CurveWritesTheGovernorsLevelsFromTheMeasuredSettings) {
    const fs::path dir = fresh_dir("tradeoff_cli_curve");
    const fs::path curves = dir / "curves.json";
    const auto run_knob = [&](const char* knob, const char* extra = "") {
        return run_tradeoff(dir, scene("sun_shadows.json"), tiny_hmd_file(dir), knob, "--frames 1 --scale 1",
                            " --curve '" + curves.string() + "' " + extra);
    };
    const CliRun shading = run_knob("shading_rate");
    ASSERT_EQ(shading.exit_code, 0) << shading.err;
    const nlohmann::json tradeoff = read_json(dir / "t.json");
    const nlohmann::json file = read_json(curves);
    EXPECT_EQ(file["scene"], "sun_shadows.json");
    EXPECT_EQ(file["hmd"], "tiny-64");
    EXPECT_EQ(file["scale"], 1.0);
    const nlohmann::json& curve = file["knobs"]["shading_rate"];
    ASSERT_EQ(curve["levels"].size(), 3u);  // per pixel, beyond 2 m, everything per vertex
    EXPECT_EQ(curve["cost"][0], 1.0);
    EXPECT_EQ(curve["error"][0], 0.0);
    // Level 2 (everything per vertex) is the ladder's first setting: its panel error and
    // its GPU time over the reference's.
    const nlohmann::json& all = tradeoff["settings"][0];
    ASSERT_EQ(all["per_vertex_beyond_m"], 0.0);
    EXPECT_DOUBLE_EQ(curve["error"][2].get<double>(), all["panel"]["rmse"].get<double>());
    EXPECT_GT(curve["error"][2].get<double>(), 0.0);
    EXPECT_DOUBLE_EQ(curve["cost"][2].get<double>(), all["gpu_ms"].get<double>() / tradeoff["reference"]["gpu_ms"].get<double>());
    // The tiny headset's panel is the render image through a flat lens: not the HDR error.
    EXPECT_NE(all["panel"]["rmse"].get<double>(), all["rmse"].get<double>());

    const CliRun resolution = run_knob("resolution");
    ASSERT_EQ(resolution.exit_code, 0) << resolution.err;
    const nlohmann::json both = read_json(curves);
    ASSERT_EQ(both["knobs"]["resolution"]["levels"].size(), 9u);  // the governor's nine scales
    EXPECT_EQ(both["knobs"]["shading_rate"], curve);                 // kept
    const nlohmann::json& res = both["knobs"]["resolution"]["error"];
    EXPECT_GT(res[8].get<double>(), res[1].get<double>());  // a quarter's error above 0.84's

    for (const CliRun& refused : {run_knob("shadows"), run_knob("resolution", "--settings 2")}) {
        EXPECT_EQ(refused.exit_code, 2) << refused.err;
        EXPECT_NE(refused.err.find("--curve"), std::string::npos) << refused.err;
    }
}

TEST(TradeoffCli, TinyAoRunMeasuresTheObscuranceAgainstTheFullEstimate) {
    TinyRun t;
    ASSERT_NO_FATAL_FAILURE(tiny_knob_run("tradeoff_cli_ao", "ao.json", "ao", t));
    const nlohmann::json& json = t.json;
    EXPECT_EQ(json["reference"]["ao"]["samples"], 1024);
    EXPECT_EQ(json["reference"]["ao"]["block"], 1);
    ASSERT_EQ(json["settings"].size(), 2u);
    for (const nlohmann::json& m : json["settings"]) {
        expect_measurement(m);
        for (const char* pass : {"ao_depth", "ao", "forward"}) EXPECT_TRUE(m["pass_gpu_ms"].contains(pass)) << pass;
        EXPECT_GT(m["rmse"].get<double>(), 0.0) << "16 or 64 samples are not the 1024-sample reference";
        EXPECT_LE(m["rmse"].get<double>(), 1.0) << "an obscurance error, in [0, 1]";
        EXPECT_GT(m["ao"]["cost_over_forward"].get<double>(), 0.0);
        EXPECT_GT(m["ao"]["cost_over_render_work"].get<double>(), 0.0);
        EXPECT_LT(m["ao"]["cost_over_render_work"].get<double>(), 1.0);
    }
    // N = 16 then 64, both M = 1: more samples of the same estimate are nearer the reference.
    expect_error_falls_toward_the_reference(json["settings"]);
    EXPECT_TRUE(is_png(t.dir / "t.png"));
}

TEST(TradeoffCli, SceneWithoutAoIsRefusedForAo) {
    const fs::path dir = fresh_dir("tradeoff_cli_no_ao");
    expect_refused(dir, tiny_run(dir, scene("sun_shadows.json"), "ao"), "no effects.ao");
}

TEST(TradeoffCli, SceneWithoutShadowsIsRefused) {
    const fs::path dir = fresh_dir("tradeoff_cli_no_shadows");
    const fs::path file = dir / "unshadowed.json";
    std::ofstream(file) << R"({"environment": {"constant": [0.2, 0.2, 0.2]},
        "lights": [{"type": "directional", "direction": [0, -1, 0], "intensity": 3}]})";
    expect_refused(dir, tiny_run(dir, file.string(), "shadows"), "no shadow-casting directional light");
}

TEST(TradeoffCli, SceneWithoutEnvironmentIsRefusedForIbl) {
    const fs::path dir = fresh_dir("tradeoff_cli_no_environment");
    const fs::path file = dir / "dark.json";
    std::ofstream(file) << R"({"lights": [{"type": "directional", "direction": [0, -1, 0], "shadows": {}}]})";
    expect_refused(dir, tiny_run(dir, file.string(), "ibl"), "no environment");
}

TEST(TradeoffCli, SceneWithoutGeometryIsRefusedForShadingRate) {
    const fs::path dir = fresh_dir("tradeoff_cli_no_geometry");
    const fs::path file = dir / "empty.json";
    std::ofstream(file) << R"({"environment": {"constant": [0.2, 0.2, 0.2]}})";
    expect_refused(dir, tiny_run(dir, file.string(), "shading_rate"), "no geometry");
}

TEST(TradeoffCli, SceneWithoutGeometryIsRefusedForAntialiasing) {
    const fs::path dir = fresh_dir("tradeoff_cli_no_geometry_aa");
    const fs::path file = dir / "empty.json";
    std::ofstream(file) << R"({"environment": {"constant": [0.2, 0.2, 0.2]}})";
    expect_refused(dir, tiny_run(dir, file.string(), "antialiasing"), "no geometry");
}

TEST(TradeoffCli, UnknownKnobIsRefused) {
    const fs::path dir = fresh_dir("tradeoff_cli_bad_knob");
    expect_refused(dir, tiny_run(dir, scene("sun_shadows.json"), "bloom"), "--knob");
}

}  // namespace
}  // namespace parallax
