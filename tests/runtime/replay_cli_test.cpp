// `parallax replay` run as a user would, with validation on (PARALLAX_VALIDATION=1): a
// short offline replay on a 64x64 headset succeeds and writes everything it promised; a
// bad trace fails with exit 2 and one line that names the file.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render/hmd/hmd_profile.hpp"
#include "tests/cli_output.hpp"
#include "tests/cli_testing.hpp"
#include "tracking/predictor_registry.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

using testing::CliRun;
using testing::fresh_dir;
using testing::tiny_hmd_file;
using testing::run_parallax;
using testing::slurp;

TEST(ReplayCli, ShortOfflineReplayWithValidationWritesReportFramesAndContactSheet) {
    const fs::path dir = fresh_dir("replay_cli_ok");
    const fs::path report = dir / "report.json", frames = dir / "frames";
    const CliRun run = run_parallax("replay --offline --seconds 0.5 --hmd '" + tiny_hmd_file(dir).string() +
                                     "' --frames '" + frames.string() + "' --frames-every 0.1 --report '" +
                                     report.string() + "' --plot '" + (dir / "plot.png").string() + "' --timeline '" +
                                     (dir / "timeline.json").string() + "'",
                                 dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    std::ifstream in(report);
    const nlohmann::json json = nlohmann::json::parse(in);
    EXPECT_EQ(json["mode"], "offline");
    EXPECT_EQ(json["hmd"], "tiny-64");
    EXPECT_EQ(json["refresh_hz"].get<double>(), 90.0);
    EXPECT_EQ(json["frames"].get<size_t>(), json["per_frame"].size());
    EXPECT_GE(json["frames"].get<int>(), 40);  // 0.5 s at 90 Hz, less the first lead
    EXPECT_EQ(json["missed_frames"].get<int>(), 0);  // offline never misses
    // Offline never consults the governor (identical images every run), and says so.
    EXPECT_FALSE(json["governor_enabled"].get<bool>());
    EXPECT_NE(json["governor_note"].get<std::string>().find("--offline"), std::string::npos);
    EXPECT_FALSE(json["divisor_lock"].get<bool>());
    EXPECT_EQ(json["panel"], "native");  // the default: a headset's panel
    EXPECT_EQ(json["panel_extent_last_frame"], nlohmann::json({64, 64}));
    EXPECT_TRUE(json["refreshes_without_new_frame_pct"].is_number());
    EXPECT_EQ(json["refreshes_without_new_frame"].get<int>(), 0);  // offline: one frame per refresh
    EXPECT_EQ(json["gpu_timestamp_calibration"], "VK_EXT_calibrated_timestamps");
    EXPECT_NE(run.out.find("panel native"), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("refreshes without a new frame"), std::string::npos) << run.out;
    const nlohmann::json timeline = nlohmann::json::parse(slurp(dir / "timeline.json"));
    EXPECT_EQ(timeline["otherData"]["panel"], "native");
    EXPECT_TRUE(timeline["otherData"]["refreshes_without_new_frame_pct"].is_number());
    EXPECT_TRUE(json["timewarp"].get<bool>());
    EXPECT_FALSE(json["device"].get<std::string>().empty());
    EXPECT_FALSE(json["stereo"].get<std::string>().empty());
    EXPECT_GE(json["passes"].size(), 2u);
    EXPECT_TRUE(json["prediction_error_deg"]["p99"].is_number());
    EXPECT_EQ(json["predictor"], default_predictor_model());  // the replay uses predict's default
    EXPECT_TRUE(json["display_error_deg"]["p99"].is_number());
    EXPECT_TRUE(fs::exists(dir / "plot.png"));
    EXPECT_TRUE(fs::exists(dir / "timeline.json"));
    EXPECT_TRUE(fs::exists(frames / "contact_sheet.png"));
    EXPECT_TRUE(fs::exists(frames / "frame_000000_left.png"));
    EXPECT_TRUE(fs::exists(frames / "frame_000000_right.png"));
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(frames)) {
        EXPECT_EQ(e.path().filename().string().rfind(".replay-staging", 0), std::string::npos) << "staging left behind";
        pngs += e.path().extension() == ".png" ? 1 : 0;
    }
    EXPECT_EQ(pngs, 2 * 5 + 1);  // a capture every 0.1 s of 0.5 s, two eyes, plus the sheet
}

TEST(ReplayCli, BadTraceExitsTwoWithOneLineNamingTheFile) {
    const fs::path dir = fresh_dir("replay_cli_bad_trace");
    const fs::path trace = dir / "broken_trace.csv";
    std::ofstream(trace) << "t_ns,px,py,pz,qx,qy,qz,qw\n0,0,1.6,0,0,0,0,1\nnot-a-number,0,0,0,0,0,0,1\n";
    const fs::path report = dir / "report.json";
    const CliRun run = run_parallax("replay --offline --seconds 0.5 --trace '" + trace.string() + "' --report '" +
                                     report.string() + "'",
                                 dir);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    ASSERT_FALSE(run.err.empty());
    EXPECT_EQ(run.err.find('\n'), run.err.size() - 1) << "more than one line: " << run.err;
    EXPECT_NE(run.err.find("broken_trace.csv"), std::string::npos) << run.err;
    EXPECT_FALSE(fs::exists(report));
}

// --pose places the trace's start: the report gives it back, the embedded scene's default
// (the eye height, looking down −Z) renders byte for byte as no flag does (offline frames
// are deterministic), and the same place turned round renders another frame.
TEST(ReplayCli, ThePoseFlagPlacesTheTracesStart) {
    const fs::path dir = fresh_dir("replay_cli_pose");
    const auto replay = [&](const std::string& name, const std::string& pose) {
        const CliRun run = run_parallax("replay --offline --quiet --seconds 0.1 --frames-every 0.2 --hmd '" +
                                            tiny_hmd_file(dir).string() + "' " + pose + " --frames '" +
                                            (dir / name).string() + "' --report '" + (dir / (name + ".json")).string() + "'",
                                        dir);
        EXPECT_EQ(run.exit_code, 0) << run.err;
        return slurp(dir / name / "frame_000000_left.png");
    };
    const std::string framed = replay("framed", "");
    const std::string ahead = replay("ahead", "--pose 0,1.6,0,0,0,0,1");
    const std::string behind = replay("behind", "--pose 0,1.6,0,0,1,0,0");
    EXPECT_EQ(nlohmann::json::parse(slurp(dir / "behind.json"))["start_pose"], nlohmann::json({0, 1.6, 0, 0, 1, 0, 0}));
    ASSERT_FALSE(framed.empty());
    EXPECT_EQ(framed, ahead) << "the default start is the eye height looking down -Z";
    EXPECT_NE(behind, ahead) << "--pose did not move the trace";

    const fs::path report = dir / "bad.json";
    const CliRun bad = run_parallax("replay --offline --seconds 0.1 --pose 0,1.6,0 --report '" + report.string() + "'", dir);
    EXPECT_EQ(bad.exit_code, 2) << bad.err;
    EXPECT_EQ(bad.err.find('\n'), bad.err.size() - 1) << "more than one line: " << bad.err;
    EXPECT_NE(bad.err.find("--pose"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(report));
}

// --panel follow-scale shrinks the panel passes with the governor's scale; the report, the
// summary line and the timeline say which ran. Realtime on the tiny headset at a fixed
// scale of 0.5, so the panel is 32x32 whatever the governor would do.
TEST(ReplayCli, PanelFollowScaleIsReportedAndShrinksThePanel) {
    const fs::path dir = fresh_dir("replay_cli_panel");
    const fs::path report = dir / "report.json";
    const CliRun run = run_parallax("replay --realtime --quiet --seconds 0.3 --no-governor --scale 0.5 --panel follow-scale "
                                     "--hmd '" + tiny_hmd_file(dir).string() + "' --report '" + report.string() +
                                     "' --timeline '" + (dir / "timeline.json").string() + "'",
                                 dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const nlohmann::json json = nlohmann::json::parse(slurp(report));
    EXPECT_EQ(json["panel"], "follow-scale");
    EXPECT_EQ(json["panel_extent_last_frame"], nlohmann::json({32, 32}));
    EXPECT_FALSE(json["governor_enabled"].get<bool>());
    EXPECT_TRUE(json["divisor_lock"].get<bool>());
    EXPECT_NE(run.out.find("panel follow-scale"), std::string::npos) << run.out;
    EXPECT_EQ(nlohmann::json::parse(slurp(dir / "timeline.json"))["otherData"]["panel"], "follow-scale");
}

// The governor's anti-aliasing knobs join its ladder only when the scene starts with
// something to lower (runtime/antialiasing_knobs.hpp): the first governor entry lists every
// registered knob at level 0.
TEST(ReplayCli, TheGovernorTakesTheSceneAntialiasingAsKnobs) {
    const fs::path dir = fresh_dir("replay_cli_aa_knobs");
    const fs::path scene = dir / "aa.json";
    std::ofstream(scene) << R"({"environment": {"constant": [0.2, 0.2, 0.2]},
        "lights": [{"type": "directional", "direction": [0, -1, -0.5], "intensity": 3}],
        "antialiasing": {"msaa": 4, "post": "fxaa"}})";
    const auto knobs_of = [&](const std::string& extra) {
        const fs::path report = dir / "report.json";
        const CliRun run = run_parallax("replay --realtime --quiet --seconds 0.2 --hmd '" + tiny_hmd_file(dir).string() +
                                            "' --scene '" + scene.string() + "' " + extra + " --report '" +
                                            report.string() + "'",
                                        dir);
        EXPECT_EQ(run.exit_code, 0) << run.err;
        const nlohmann::json json = nlohmann::json::parse(slurp(report));
        EXPECT_TRUE(json["governor_enabled"].get<bool>());
        std::vector<std::string> names;
        for (const auto& [name, level] : json["governor"][0]["knobs"].items()) {
            EXPECT_EQ(level, 0) << name;
            names.push_back(name);
        }
        return names;
    };
    // The report's knobs are a JSON object: names sorted.
    EXPECT_EQ(knobs_of(""), (std::vector<std::string>{"ibl_level", "msaa", "post_filter", "shading_rate"}));
    EXPECT_EQ(knobs_of("--msaa 1"), (std::vector<std::string>{"ibl_level", "post_filter", "shading_rate"}));
}

// A foveated replay adds the periphery's scale and the inset's size as knobs (listed in
// the report's governor entries); an unfoveated one does not.
TEST(ReplayCli, TheGovernorTakesFoveationAsKnobsOnlyWhenFoveated) {
    const fs::path dir = fresh_dir("replay_cli_foveation_knobs");
    const auto knobs_of = [&](const std::string& extra) {
        const fs::path report = dir / "report.json";
        const CliRun run = run_parallax("replay --realtime --quiet --seconds 0.2 --hmd '" + tiny_hmd_file(dir).string() +
                                            "' " + extra + " --report '" + report.string() + "'",
                                        dir);
        EXPECT_EQ(run.exit_code, 0) << run.err;
        const nlohmann::json json = nlohmann::json::parse(slurp(report));
        std::vector<std::string> names;
        for (const auto& [name, level] : json["governor"][0]["knobs"].items()) names.push_back(name);
        return names;
    };
    EXPECT_EQ(knobs_of("--foveation fixed"), (std::vector<std::string>{"ibl_level", "inset", "periphery_scale", "shading_rate"}));
    EXPECT_EQ(knobs_of("--foveation off"), (std::vector<std::string>{"ibl_level", "shading_rate"}));
}

// Before the clock runs, a realtime replay times its start level and, calibrating, lowers
// while a calibration frame is over the governor's lowering line (92 % of the budget;
// runtime/start_calibration.hpp). The report lists the frames; the governor's log has one
// change at frame 0 per lowering; the loop's first frame runs at the last frame's level.
// --no-start-calibration times level 0 only (the pacer's first estimate) and starts there.
TEST(ReplayCli, CalibrationFramesChooseTheStartLevelAndTheReportListsThem) {
    const fs::path dir = fresh_dir("replay_cli_calibration");
    const fs::path report = dir / "report.json";
    // 240 Hz: a 2.2 ms budget, which even the tiny headset's full quality misses here.
    const std::string args = "replay --realtime --quiet --seconds 0.2 --rate 240 --hmd '" + tiny_hmd_file(dir).string() +
                             "' --report '" + report.string() + "'";
    const CliRun run = run_parallax(args, dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    nlohmann::json json = nlohmann::json::parse(slurp(report));
    const nlohmann::json& start = json["start_calibration"];
    EXPECT_TRUE(start["calibrated"].get<bool>());
    const nlohmann::json& frames = start["frames"];
    ASSERT_FALSE(frames.empty());
    const double line_ms = 0.92 * json["frame_budget_ms"].get<double>();
    const int floor = int(json["governor_ladder"]["rungs"].size()) - 1;
    size_t descent = 0;  // the frames before the first one at the start level
    while (frames[descent]["level"] != frames.back()["level"]) ++descent;
    for (size_t i = 0; i < descent; ++i) {
        EXPECT_GT(frames[i]["frame_ms"].get<double>(), line_ms) << "frame " << i << " lowered without being over";
        EXPECT_GT(frames[i + 1]["level"].get<int>(), frames[i]["level"].get<int>());
        const nlohmann::json& change = json["governor"][i + 1];
        EXPECT_EQ(change["frame"], 0);
        EXPECT_EQ(change["level"], frames[i + 1]["level"]);
        EXPECT_NE(change["reason"].get<std::string>().find("calibration frame"), std::string::npos) << change;
    }
    const nlohmann::json& last = frames.back();
    EXPECT_TRUE(last["frame_ms"].get<double>() <= line_ms || last["level"].get<int>() == floor) << last;
    EXPECT_EQ(json["per_frame"][0]["quality_level"], last["level"]);
    // A floor over the budget is timed kFloorCalibrationFrames times in all, for the divisor
    // lock; a lock it takes is logged at frame 0 and holds from frame 0.
    const bool floor_over = last["level"].get<int>() == floor && last["frame_ms"].get<double>() > line_ms / 0.92;
    size_t at_last_level = 0;
    for (const nlohmann::json& f : frames) at_last_level += f["level"] == last["level"];
    EXPECT_EQ(at_last_level, floor_over ? 5u : 1u);
    const nlohmann::json& cadence = json["cadence_lock"];
    if (cadence.size() > 1 && cadence[1]["frame"] == 0) {
        EXPECT_NE(cadence[1]["reason"].get<std::string>().find("calibration"), std::string::npos) << cadence[1];
        EXPECT_EQ(json["per_frame"][0]["divisor"], cadence[1]["divisor"]);
    }
    std::printf("cadence at frame 0: 1/%d\n", json["per_frame"][0]["divisor"].get<int>());
    std::printf("calibration: %zu frames, from %.1f ms at level 0 to %.1f ms at level %d (line %.1f ms)\n",
                frames.size(), frames.front()["frame_ms"].get<double>(), last["frame_ms"].get<double>(),
                last["level"].get<int>(), line_ms);
    EXPECT_NE(run.out.find("start calibrated: level 0 "), std::string::npos) << run.out;

    const CliRun uncalibrated = run_parallax(args + " --no-start-calibration", dir);
    ASSERT_EQ(uncalibrated.exit_code, 0) << uncalibrated.err;
    json = nlohmann::json::parse(slurp(report));
    EXPECT_FALSE(json["start_calibration"]["calibrated"].get<bool>());
    ASSERT_EQ(json["start_calibration"]["frames"].size(), 1u);
    EXPECT_EQ(json["start_calibration"]["frames"][0]["level"], 0);
    EXPECT_EQ(json["per_frame"][0]["quality_level"], 0);
    EXPECT_NE(uncalibrated.out.find("start measured: level 0 "), std::string::npos) << uncalibrated.out;
}

TEST(ReplayCli, UnknownPanelModeExitsTwoForReplayAndPlainParallax) {
    const fs::path dir = fresh_dir("replay_cli_bad_panel");
    const CliRun replay = run_parallax("replay --panel half --report '" + (dir / "r.json").string() + "'", dir);
    EXPECT_EQ(replay.exit_code, 2) << replay.err;
    EXPECT_NE(replay.err.find("--panel"), std::string::npos) << replay.err;
    EXPECT_EQ(replay.err.find('\n'), replay.err.size() - 1) << "more than one line: " << replay.err;
    EXPECT_FALSE(fs::exists(dir / "r.json"));
    const CliRun plain = run_parallax("--panel half", dir);
    EXPECT_EQ(plain.exit_code, 2) << plain.err;
    EXPECT_NE(plain.err.find("--panel"), std::string::npos) << plain.err;
    EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ReplayCli, MissingTraceExitsTwoNamingTheFile) {
    const fs::path dir = fresh_dir("replay_cli_missing_trace");
    const CliRun run = run_parallax("replay --trace no_such_trace.csv --report '" + (dir / "r.json").string() + "'", dir);
    EXPECT_EQ(run.exit_code, 2) << run.err;
    EXPECT_NE(run.err.find("no_such_trace.csv"), std::string::npos) << run.err;
}

// A curves file for the embedded scene on the tiny headset at --scale 1: nine resolution
// levels (5 % saved a step for 0.01 RMSE) and a shading rate whose first step saves half
// the frame for 0.02 (runtime/governor_curves.hpp).
fs::path write_curves(const fs::path& dir, const std::string& scene = "embedded:default") {
    nlohmann::json resolution = {{"levels", nlohmann::json::array()}, {"cost", nlohmann::json::array()},
                                 {"error", nlohmann::json::array()}};
    for (int i = 0; i < 9; ++i) {
        resolution["levels"].push_back(std::to_string(i));
        resolution["cost"].push_back(1.0 - 0.05 * i);
        resolution["error"].push_back(0.01 * i);
    }
    const nlohmann::json file = {
        {"scene", scene}, {"hmd", "tiny-64"}, {"scale", 1.0},
        {"knobs", {{"resolution", resolution},
                   {"shading_rate", {{"levels", {"a", "b", "c"}}, {"cost", {1.0, 0.5, 0.45}}, {"error", {0.0, 0.02, 0.05}}}},
                   // The embedded scene's environment lighting: dear in error, so never the first step.
                   {"ibl_level", {{"levels", {"a", "b", "c"}}, {"cost", {1.0, 0.95, 0.9}}, {"error", {0.0, 0.2, 0.3}}}}}}};
    const fs::path path = dir / "curves.json";
    std::ofstream(path) << file.dump(2);
    return path;
}

// With --curves the governor's ladder is planned by the measured trade: its first step is
// the shading rate's (half the frame for 0.02), not the first resolution step the fixed
// order takes, and --ladder fixed keeps the fixed order with the same file. --quality-error
// renders the captured frames again at full quality: at a fixed full-quality scale every
// one is identical (0).
TEST(ReplayCli, CurvesPlanTheLadderByTheMeasuredTradeAndFixedKeepsTheOrder) {
    const fs::path dir = fresh_dir("replay_cli_curves");
    const fs::path curves = write_curves(dir), report = dir / "report.json";
    const auto ladder_of = [&](const std::string& extra) {
        const CliRun run = run_parallax("replay --realtime --quiet --seconds 0.2 --hmd '" + tiny_hmd_file(dir).string() +
                                            "' --curves '" + curves.string() + "' " + extra + " --report '" +
                                            report.string() + "'",
                                        dir);
        EXPECT_EQ(run.exit_code, 0) << run.err;
        return nlohmann::json::parse(slurp(report))["governor_ladder"];
    };
    const nlohmann::json trade = ladder_of("");
    EXPECT_EQ(trade["order"], "measured trade");
    EXPECT_EQ(trade["rungs"][1], nlohmann::json({0, 1, 0}));
    const nlohmann::json fixed = ladder_of("--ladder fixed");
    EXPECT_EQ(fixed["order"], "fixed");
    EXPECT_EQ(fixed["rungs"][1], nlohmann::json({1, 0, 0}));

    const CliRun quality = run_parallax("replay --offline --quiet --seconds 0.4 --frames-every 0.1 --quality-error --hmd '" +
                                            tiny_hmd_file(dir).string() + "' --report '" + report.string() + "'",
                                        dir);
    ASSERT_EQ(quality.exit_code, 0) << quality.err;
    const nlohmann::json q = nlohmann::json::parse(slurp(report))["quality_error"];
    EXPECT_GE(q["frames"].get<int>(), 3);
    EXPECT_EQ(q["mean_rmse"].get<double>(), 0.0);
    EXPECT_EQ(q["samples"].size(), q["frames"].get<size_t>());
}

TEST(ReplayCli, CurvesOfAnotherSceneAndALadderWithoutCurvesAreRefused) {
    const fs::path dir = fresh_dir("replay_cli_bad_curves");
    const fs::path report = dir / "r.json";
    const std::string hmd = " --hmd '" + tiny_hmd_file(dir).string() + "' --report '" + report.string() + "'";
    const CliRun other = run_parallax("replay --curves '" + write_curves(dir, "shafts.json").string() + "'" + hmd, dir);
    EXPECT_EQ(other.exit_code, 2) << other.err;
    EXPECT_NE(other.err.find("curves.json: measured for scene shafts.json, not embedded:default"), std::string::npos)
        << other.err;
    EXPECT_EQ(other.err.find('\n'), other.err.size() - 1) << "more than one line: " << other.err;
    const CliRun ladder = run_parallax("replay --ladder trade" + hmd, dir);
    EXPECT_EQ(ladder.exit_code, 2) << ladder.err;
    EXPECT_NE(ladder.err.find("--ladder"), std::string::npos) << ladder.err;
    const CliRun many = run_parallax("replay --quality-error --frames-every 0.01" + hmd, dir);  // 1000 of the 10 s trace
    EXPECT_EQ(many.exit_code, 2) << many.err;
    EXPECT_NE(many.err.find("captures would be held in memory"), std::string::npos) << many.err;
    const CliRun follow = run_parallax("replay --quality-error --panel follow-scale" + hmd, dir);
    EXPECT_EQ(follow.exit_code, 2) << follow.err;
    EXPECT_NE(follow.err.find("--quality-error"), std::string::npos) << follow.err;
    EXPECT_FALSE(fs::exists(report));
}

// `replay --measure-curves FILE` writes the curves of the replay's governor knobs
// (ReplaySession::measure_curves, whose coverage replay_test checks) for this scene,
// headset and scale, and the same replay with --curves plans its ladder from them. It
// measures instead of running: a --report beside it is refused and nothing is written.
TEST(ReplayCli, MeasureCurvesWritesWhatTheSameReplayPlansFrom) {
    const fs::path dir = fresh_dir("replay_cli_measure_curves");
    const fs::path curves = dir / "curves.json", report = dir / "report.json";
    const std::string args = " --quiet --hmd '" + tiny_hmd_file(dir).string() + "'";
    const CliRun measure = run_parallax(
        "replay" + args + " --seconds 1 --measure-curves '" + curves.string() + "' --curve-poses 2 --curve-frames 1", dir);
    ASSERT_EQ(measure.exit_code, 0) << measure.err;
    EXPECT_NE(measure.out.find(curves.string()), std::string::npos) << measure.out;
    const nlohmann::json file = nlohmann::json::parse(slurp(curves));
    EXPECT_EQ(file["scene"], "embedded:default");
    EXPECT_EQ(file["hmd"], "tiny-64");
    EXPECT_EQ(file["knobs"]["resolution"]["levels"].size(), 9u);
    EXPECT_GT(file["knobs"]["resolution"]["error"][8].get<double>(), 0.0);
    EXPECT_EQ(file["knobs"]["shading_rate"]["cost"][0], 1.0);

    const CliRun replay = run_parallax("replay --realtime" + args + " --seconds 0.3 --curves '" + curves.string() +
                                           "' --report '" + report.string() + "'",
                                       dir);
    ASSERT_EQ(replay.exit_code, 0) << replay.err;
    EXPECT_EQ(nlohmann::json::parse(slurp(report))["governor_ladder"]["order"], "measured trade");

    const fs::path other = dir / "other.json";
    const CliRun both = run_parallax("replay" + args + " --measure-curves '" + other.string() + "' --report '" +
                                         (dir / "r2.json").string() + "'",
                                     dir);
    EXPECT_EQ(both.exit_code, 2) << both.err;
    EXPECT_NE(both.err.find("--measure-curves"), std::string::npos) << both.err;
    EXPECT_FALSE(fs::exists(other));
}

}  // namespace
}  // namespace parallax
