// `parallax budget` as CI runs it, with validation on (PARALLAX_VALIDATION=1) and the real
// renderer: work counters of known draws, a counter limit one below what was measured
// fails with exit 3, a baseline whose frame times were shifted is called regressed, JUnit
// XML that the schema CI tools read accepts, and a malformed budget file is exit 2 with one
// line naming the file and the JSON path.
#include <cmath>
#include <cstdlib>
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
using nlohmann::json;
using testing::CliRun;
using testing::fresh_dir;
using testing::line_count;
using testing::run_parallax;
using testing::slurp;
using testing::tiny_hmd_file;

constexpr uint32_t kTinyPixels = 64 * 64;  // tests/cli_output.hpp's headset, per eye

// One offline case of the embedded scene on the tiny headset, two-pass or multiview.
json tiny_case(const fs::path& dir, const std::string& name, int frames, const std::string& stereo = "auto") {
    return {{"name", name}, {"hmd", tiny_hmd_file(dir).string()}, {"frames", frames}, {"mode", "offline"},
            {"stereo", stereo}};
}

fs::path write_budget(const fs::path& dir, const std::string& file, const json& budget) {
    const fs::path path = dir / file;
    std::ofstream(path) << budget.dump(2);
    return path;
}

CliRun run_budget(const fs::path& budget, const fs::path& dir, const std::string& extra = "") {
    return run_parallax("budget --quiet --budget '" + budget.string() + "' --report '" + (dir / "report.json").string() +
                            "' --junit '" + (dir / "junit.xml").string() + "' --markdown '" +
                            (dir / "table.md").string() + "' " + extra,
                        dir);
}

json read_json(const fs::path& file) { return json::parse(slurp(file)); }

const json& find_check(const json& report, const std::string& metric) {
    for (const json& c : report["checks"])
        if (c["metric"] == metric) return c;
    static const json none;
    ADD_FAILURE() << "no check " << metric;
    return none;
}

// The counters of known draws: the composite (there with tone mapping; without effects the
// forward pass writes the display image itself) is a fullscreen pass over the 64×64 render
// size drawn as two triangles inside the viewport (fullscreen_quad.cpp, 6 vertices), so per
// eye it runs 6 vertices, passes 2 primitives and shades every pixel at least once.
// lavapipe shades 4×4 stamps, and a stamp on the triangles' shared diagonal is shaded by
// both (measured: 4096 + 16·16 per eye here, 28160 + 16·64 at 160×176, 6000 + 16·30 at
// 100×60): whole stamps, at most one per stamp row plus one per column, 16·(W/4 + H/4). The same case twice gives the
// same counters (they do not depend on the machine's load), and a limit one below the
// measured count fails the run with exit 3 and a JUnit failure.
TEST(BudgetCli, CountersOfKnownDrawsAndALimitOneBelowFailsWithExit3) {
    const fs::path dir = fresh_dir("budget_cli_counters");
    json tiny = tiny_case(dir, "tiny", 4);
    tiny["effects"] = {{"tonemap", json::object()}};
    const fs::path budget = write_budget(dir, "budget.json", {{"cases", {tiny}}});
    const CliRun first = run_budget(budget, dir);
    ASSERT_EQ(first.exit_code, 0) << first.err << first.out;
    const json measured = read_json(dir / "report.json");
    const json& values = measured["cases"][0]["values"];
    const double composite_per_eye = values["counters.composite.fragment_shader_invocations"].get<double>() / 2.0;
    EXPECT_GE(composite_per_eye, kTinyPixels);
    EXPECT_LE(composite_per_eye, kTinyPixels + 16.0 * (64 / 4 + 64 / 4));
    EXPECT_EQ(std::fmod(composite_per_eye - kTinyPixels, 16.0), 0.0);
    EXPECT_EQ(values["counters.composite.vertex_shader_invocations"].get<double>(), 2.0 * 6.0);
    EXPECT_EQ(values["counters.composite.clipping_primitives"].get<double>(), 2.0 * 2.0);
    EXPECT_GT(values["counters.forward.vertex_shader_invocations"].get<double>(), 0.0);
    EXPECT_GT(values["counters.forward.fragment_shader_invocations"].get<double>(), 0.0);
    EXPECT_GT(values["counters.frame.draw_calls"].get<double>(), 0.0);
    // The embedded scene has opaque geometry and the sky, nothing blended: two pipelines
    // per view scope, and "auto" on lavapipe records the forward pass once per eye.
    EXPECT_EQ(values["counters.frame.pipeline_binds"].get<double>(), 2.0 * 2.0);
    EXPECT_GT(values["counters.frame.uploaded_bytes"].get<double>(), 0.0);
    EXPECT_EQ(measured["cases"][0]["frames"].get<int>(), 4);

    const double fragments = values["counters.forward.fragment_shader_invocations"].get<double>();
    json at_limit = tiny;
    at_limit["limits"] = {{"counters", {{"forward", {{"fragment_shader_invocations", fragments}}}}}};
    const CliRun exact = run_budget(write_budget(dir, "exact.json", {{"cases", {at_limit}}}), dir);
    ASSERT_EQ(exact.exit_code, 0) << exact.err << exact.out;
    const json again = read_json(dir / "report.json");
    for (const auto& [metric, value] : values.items()) {
        if (metric.rfind("counters.", 0) == 0) {
            EXPECT_EQ(again["cases"][0]["values"][metric], value) << metric;
        }
    }

    json below = at_limit;
    below["limits"]["counters"]["forward"]["fragment_shader_invocations"] = fragments - 1;
    const CliRun over = run_budget(write_budget(dir, "below.json", {{"cases", {below}}}), dir);
    EXPECT_EQ(over.exit_code, 3) << over.err << over.out;
    const json report = read_json(dir / "report.json");
    EXPECT_EQ(report["verdict"], "fail");
    EXPECT_EQ(find_check(report, "counters.forward.fragment_shader_invocations")["status"], "fail");
    const std::string junit = slurp(dir / "junit.xml");
    EXPECT_NE(junit.find("name=\"counters.forward.fragment_shader_invocations\""), std::string::npos);
    EXPECT_NE(junit.find("<failure message=\"over budget"), std::string::npos) << junit;
    EXPECT_NE(slurp(dir / "table.md").find("**FAIL**"), std::string::npos);
    const std::string xmllint = "xmllint --noout --schema '" + std::string(PARALLAX_SOURCE_DIR) +
                                "/tests/runtime/junit.xsd' '" + (dir / "junit.xml").string() + "' 2>'" +
                                (dir / "xmllint.txt").string() + "'";
    EXPECT_EQ(std::system(xmllint.c_str()), 0) << slurp(dir / "xmllint.txt");
}

// A still pose renders the same frame whatever the timing: its counters are the same in
// realtime (which may miss refreshes on a loaded machine) as offline.
TEST(BudgetCli, StillPoseCountersAreTheSameRealtimeAndOffline) {
    const fs::path dir = fresh_dir("budget_cli_still");
    json realtime = tiny_case(dir, "realtime", 5), offline = tiny_case(dir, "offline", 5);
    for (json* c : {&realtime, &offline}) (*c)["pose"] = "still";
    realtime["mode"] = "realtime";
    realtime["governor"] = false;  // the governor would change the resolution with the load
    const CliRun run = run_budget(write_budget(dir, "still.json", {{"cases", {realtime, offline}}}), dir);
    ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
    const json report = read_json(dir / "report.json");
    const json& a = report["cases"][0]["values"];
    const json& b = report["cases"][1]["values"];
    EXPECT_EQ(report["cases"][0]["frames"].get<int>(), 5);  // a frame count, not a duration
    int counters = 0;
    for (const auto& [metric, value] : a.items()) {
        if (metric.rfind("counters.", 0) == 0) {
            EXPECT_EQ(b[metric], value) << metric;
            ++counters;
        }
    }
    EXPECT_GE(counters, 2 * 4 + 4);  // forward and lens_mesh (no composite without effects), and the frame's four
}

// A baseline whose per-frame frame times were all divided by 10: this run is ten times as
// slow as it says, which the U test calls regressed (exit 3 with times enforced); the
// counters, the same in both, are "same". Multiplied by 10 instead, it is an improvement,
// and that check passes. Ten, not two: two runs a minute apart on this shared machine have
// differed by 1.8x in median frame time (docs/budget.md), so a factor 2 can flake.
TEST(BudgetCli, BaselineWithShiftedFrameTimesIsRegressed) {
    const fs::path dir = fresh_dir("budget_cli_baseline");
    const fs::path budget =
        write_budget(dir, "budget.json", {{"enforce", {"times", "counters"}}, {"cases", {tiny_case(dir, "tiny", 30)}}});
    const CliRun first = run_budget(budget, dir, "--write-baseline '" + (dir / "baseline.json").string() + "'");
    ASSERT_EQ(first.exit_code, 0) << first.err << first.out;
    auto shifted = [&](double factor, const std::string& name) {
        json base = read_json(dir / "baseline.json");
        for (json& t : base["cases"][0]["samples"]["frame_time_ms"]) t = t.get<double>() * factor;
        std::ofstream(dir / name) << base.dump();
        return dir / name;
    };
    const CliRun slower = run_budget(budget, dir, "--baseline '" + shifted(0.1, "tenth.json").string() + "'");
    EXPECT_EQ(slower.exit_code, 3) << slower.err << slower.out;
    const json report = read_json(dir / "report.json");
    const json& times = find_check(report, "baseline.frame_time_ms");
    EXPECT_EQ(times["change"], "regressed");
    EXPECT_EQ(times["status"], "fail");
    EXPECT_LT(times["p"].get<double>(), 0.01);
    EXPECT_GT(times["effect"].get<double>(), 2.0);
    EXPECT_EQ(find_check(report, "baseline.counters.forward.fragment_shader_invocations")["change"], "same");

    // The exit code is not asserted here: the unshifted per-pass GPU times are compared too,
    // and on a shared machine they may really differ between two runs a minute apart.
    const CliRun faster = run_budget(budget, dir, "--baseline '" + shifted(10.0, "tenfold.json").string() + "'");
    ASSERT_TRUE(faster.exit_code == 0 || faster.exit_code == 3) << faster.err << faster.out;
    const json after = read_json(dir / "report.json");
    const json& improved = find_check(after, "baseline.frame_time_ms");
    EXPECT_EQ(improved["change"], "improved");
    EXPECT_EQ(improved["status"], "pass");
}

// A case's "image_hashes": every displayed frame's panel images hashed; two repeats of an
// offline case render the same images, and a later run against that report as baseline is
// "same". The same case with an "effects" block of its own (tone mapping in place of the
// scene's none) renders other images: "changed", exit 3 — and its counters show the passes
// the effect added. One hash altered in the baseline names that frame.
TEST(BudgetCli, ImageHashesRepeatAndAnEffectsBlockChangesThem) {
    const fs::path dir = fresh_dir("budget_cli_hashes");
    json c = tiny_case(dir, "tiny", 3);
    c["image_hashes"] = true;
    const fs::path budget = write_budget(dir, "budget.json", {{"repeats", 2}, {"cases", {c}}});
    const CliRun first = run_budget(budget, dir, "--write-baseline '" + (dir / "baseline.json").string() + "'");
    ASSERT_EQ(first.exit_code, 0) << first.err << first.out;
    const json report = read_json(dir / "baseline.json");
    ASSERT_EQ(report["cases"][0]["image_hashes"].size(), 3u);
    EXPECT_EQ(find_check(report, "image_hashes.repeatable")["status"], "pass");
    EXPECT_FALSE(report["cases"][0]["values"].contains("counters.luminance.fragment_shader_invocations"));

    const std::string against = "--baseline '" + (dir / "baseline.json").string() + "'";
    const CliRun same = run_budget(budget, dir, against);
    ASSERT_EQ(same.exit_code, 0) << same.err << same.out;
    EXPECT_EQ(find_check(read_json(dir / "report.json"), "baseline.image_hashes")["change"], "same");

    json toned = c;
    toned["effects"] = {{"tonemap", {{"key", 0.18}}}};
    const CliRun changed = run_budget(write_budget(dir, "toned.json", {{"cases", {toned}}}), dir, against);
    EXPECT_EQ(changed.exit_code, 3) << changed.err << changed.out;
    const json after = read_json(dir / "report.json");
    const json& check = find_check(after, "baseline.image_hashes");
    EXPECT_EQ(check["change"], "changed");
    EXPECT_EQ(check["value"].get<double>(), 3.0) << check["message"];
    EXPECT_TRUE(after["cases"][0]["values"].contains("counters.luminance.fragment_shader_invocations"));

    json base = read_json(dir / "baseline.json");
    base["cases"][0]["image_hashes"][1] = "0123456789abcdef";
    std::ofstream(dir / "altered.json") << base.dump();
    const CliRun altered = run_budget(budget, dir, "--baseline '" + (dir / "altered.json").string() + "'");
    EXPECT_EQ(altered.exit_code, 3) << altered.err << altered.out;
    const json altered_report = read_json(dir / "report.json");
    EXPECT_EQ(find_check(altered_report, "baseline.image_hashes")["message"],
              "changed: 1 of 3 frames' images differ (first: frame 1)");
}

// Hashes need an offline case, and the case's effects block is read as strictly as a scene
// file's: both errors are exit 2 naming the file and the path.
TEST(BudgetCli, ImageHashesRealtimeAndAnUnknownEffectFieldAreExit2) {
    const fs::path dir = fresh_dir("budget_cli_hashes_bad");
    json realtime = tiny_case(dir, "tiny", 2);
    realtime["mode"] = "realtime";
    realtime["image_hashes"] = true;
    const fs::path a = write_budget(dir, "realtime.json", {{"cases", {realtime}}});
    const CliRun run = run_budget(a, dir);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(line_count(run.err), 1) << run.err;
    EXPECT_NE(run.err.find(a.string() + ": cases[0].image_hashes: needs \"mode\": \"offline\""), std::string::npos)
        << run.err;

    json typo = tiny_case(dir, "tiny", 2);
    typo["effects"] = {{"bloom", {{"treshold", 1.0}}}};
    const fs::path b = write_budget(dir, "typo.json", {{"cases", {typo}}});
    const CliRun bad = run_budget(b, dir);
    EXPECT_EQ(bad.exit_code, 2);
    EXPECT_EQ(line_count(bad.err), 1) << bad.err;
    EXPECT_NE(bad.err.find(b.string() + ": cases[0].effects.bloom.treshold: unknown field"), std::string::npos)
        << bad.err;
    EXPECT_FALSE(fs::exists(dir / "report.json"));
}

// A typo in the budget file: exit 2, one line naming the file and the JSON path, no report;
// the same for a missing required field and for a baseline that is no report.
TEST(BudgetCli, UnknownFieldIsExit2NamingTheFileAndPath) {
    const fs::path dir = fresh_dir("budget_cli_unknown");
    json c = tiny_case(dir, "tiny", 2);
    c["limits"] = {{"frame_time_ms", {{"p99", 20}}}, {"misssed_frames", 0}};
    const fs::path budget = write_budget(dir, "typo.json", {{"cases", {c}}});
    const CliRun run = run_budget(budget, dir);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_EQ(line_count(run.err), 1) << run.err;
    EXPECT_NE(run.err.find(budget.string() + ": cases[0].limits.misssed_frames: unknown field"), std::string::npos)
        << run.err;
    EXPECT_FALSE(fs::exists(dir / "report.json"));
    EXPECT_FALSE(fs::exists(dir / "junit.xml"));

    const CliRun missing = run_budget(write_budget(dir, "noframes.json", {{"cases", {{{"name", "x"}}}}}), dir);
    EXPECT_EQ(missing.exit_code, 2);
    EXPECT_NE(missing.err.find("cases[0]: missing required field \"frames\""), std::string::npos) << missing.err;

    // A baseline that is not a budget report: exit 2 naming it, before any rendering.
    const fs::path good = write_budget(dir, "good.json", {{"cases", {tiny_case(dir, "tiny", 2)}}});
    std::ofstream(dir / "not_a_report.json") << R"({"frames": 3})";
    const CliRun bad_baseline = run_budget(good, dir, "--baseline '" + (dir / "not_a_report.json").string() + "'");
    EXPECT_EQ(bad_baseline.exit_code, 2);
    EXPECT_EQ(line_count(bad_baseline.err), 1) << bad_baseline.err;
    EXPECT_NE(bad_baseline.err.find((dir / "not_a_report.json").string() + ": not a parallax budget report"),
              std::string::npos)
        << bad_baseline.err;
    EXPECT_FALSE(fs::exists(dir / "report.json"));
}

}  // namespace
}  // namespace parallax
