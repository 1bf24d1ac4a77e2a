// The budget's judgement on measurements made up here (no device): a limit of an enforced
// kind fails, of another kind is noted; baseline counters within the stated tolerance are
// "same" and beyond it "regressed"; a limit on a pass the case does not run is bad input;
// the budget file is read strictly; JUnit escapes what it quotes.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "base/input_error.hpp"
#include "runtime/budget_check.hpp"
#include "runtime/budget_file.hpp"

namespace parallax {
namespace {

CaseMeasurement measured(double fragments, double frame_p99) {
    CaseMeasurement m;
    m.name = "case<1>";
    m.values = {{"counters.forward.fragment_shader_invocations", fragments}, {"frame_time_ms.p99", frame_p99}};
    m.info["passes"] = {"forward", "composite"};
    return m;
}

BudgetFile budget(std::set<MetricKind> enforce, std::vector<MetricLimit> limits) {
    BudgetFile file;
    file.source = "b.json";
    file.enforce = std::move(enforce);
    file.cases.push_back({"case<1>", {}, std::move(limits), "cases[0]"});
    return file;
}

const Check& check(const std::vector<Check>& checks, const std::string& metric) {
    for (const Check& c : checks)
        if (c.metric == metric) return c;
    throw std::runtime_error("no check " + metric);
}

TEST(BudgetCheck, EnforcedKindsFailOthersAreNoted) {
    const BudgetFile file = budget({MetricKind::Counters}, {{"counters.forward.fragment_shader_invocations", 100, "p1"},
                                                            {"frame_time_ms.p99", 10, "p2"}});
    const auto checks = evaluate(file, {measured(101, 12)}, nullptr);
    EXPECT_EQ(check(checks, "counters.forward.fragment_shader_invocations").status, CheckStatus::Fail);
    EXPECT_EQ(check(checks, "frame_time_ms.p99").status, CheckStatus::Noted);
    EXPECT_TRUE(any_failed(checks));
    const auto within = evaluate(file, {measured(100, 12)}, nullptr);
    EXPECT_FALSE(any_failed(within));  // the time is over, but only noted
    const std::string xml = junit_xml(checks);
    EXPECT_NE(xml.find("<testsuite name=\"case&lt;1&gt;\" tests=\"2\" failures=\"1\" errors=\"0\" skipped=\"1\">"),
              std::string::npos)
        << xml;
}

TEST(BudgetCheck, BaselineCountersWithinTheToleranceAreSame) {
    BudgetFile file = budget({MetricKind::Counters}, {});
    file.counter_tolerance = 0.01;
    Baseline base;
    base.cases["case<1>"].counters["counters.forward.fragment_shader_invocations"] = 1000;
    auto change = [&](double now) {
        return check(evaluate(file, {measured(now, 1)}, &base), "baseline.counters.forward.fragment_shader_invocations");
    };
    EXPECT_EQ(change(1010).change, "same");
    EXPECT_EQ(change(1011).change, "regressed");
    EXPECT_EQ(change(1011).status, CheckStatus::Fail);
    EXPECT_EQ(change(900).change, "improved");
    EXPECT_EQ(change(900).status, CheckStatus::Pass);
}

TEST(BudgetCheck, LimitOnAPassTheCaseDoesNotRunIsBadInput) {
    const BudgetFile file = budget({MetricKind::Counters}, {{"counters.bloom_bright.fragment_shader_invocations", 1,
                                                             "cases[0].limits.counters.bloom_bright"}});
    try {
        evaluate(file, {measured(1, 1)}, nullptr);
        FAIL() << "no InputError";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("b.json: cases[0].limits.counters.bloom_bright"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("forward, composite"), std::string::npos) << e.what();
    }
}

TEST(BudgetCheck, BudgetFileIsReadStrictly) {
    const auto dir = std::filesystem::temp_directory_path() / "parallax_budget_check_test";
    std::filesystem::create_directories(dir);
    auto refused = [&](const std::string& text) -> std::string {
        std::ofstream(dir / "b.json") << text;
        try {
            load_budget_file(dir / "b.json");
        } catch (const InputError& e) {
            return e.what();
        }
        return "accepted";
    };
    EXPECT_NE(refused(R"({"cases": [{"name": "a", "frames": 2, "limits": {"counters": {"forward": {"fragmnt_shader_invocations": 1}}}}]})")
                  .find("cases[0].limits.counters.forward.fragmnt_shader_invocations: unknown field"),
              std::string::npos);
    EXPECT_NE(refused(R"({"cases": [{"name": "a", "frames": 0}]})").find("cases[0].frames: value 0 is out of range"),
              std::string::npos);
    EXPECT_NE(refused(R"({"cases": [{"name": "a", "frames": 2}, {"name": "a", "frames": 2}]})").find("duplicate case name"),
              std::string::npos);
    EXPECT_NE(refused(R"({"enforce": ["time"], "cases": [{"name": "a", "frames": 2}]})").find("enforce[0]: expected one of"),
              std::string::npos);
    EXPECT_NE(refused(R"({"cases": [{"name": "a", "frames": 2, "trace": "t.csv", "pose": "still"}]})").find("exclude"),
              std::string::npos);
    std::ofstream(dir / "b.json") << R"({"enforce": ["counters"], "cases": [{"name": "a", "frames": 2, "scene": "s.json",
        "limits": {"frame_time_ms": {"p99": 20}, "counters": {"frame": {"draw_calls": 3}}}}]})";
    const BudgetFile ok = load_budget_file(dir / "b.json");
    EXPECT_EQ(ok.enforce, std::set<MetricKind>{MetricKind::Counters});
    EXPECT_EQ(ok.cases[0].spec.scene, (dir / "s.json").string());  // beside the budget file
    EXPECT_TRUE(ok.cases[0].spec.offline);                         // the default mode
    ASSERT_EQ(ok.cases[0].limits.size(), 2u);
    EXPECT_EQ(ok.cases[0].limits[1].metric, "counters.frame.draw_calls");
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace parallax
