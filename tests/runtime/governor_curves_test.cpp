// The governor's curves file (runtime/governor_curves.hpp): what `parallax tradeoff --curve`
// writes is what `parallax replay --curves` reads, merging keeps the other knobs, and bad
// files are refused with one line naming the file and the field; the measured knob hands
// its curve to the governor, which plans by it (runtime/frame/measured_knob.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "base/input_error.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/measured_knob.hpp"
#include "runtime/governor_curves.hpp"
#include "runtime/shading_rate_knob.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;

fs::path fresh_file(const std::string& name) {
    const fs::path dir = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "governor_curves" / name;
    fs::remove_all(dir);
    fs::create_directories(dir);
    return dir / "curves.json";
}

GovernorCurves sample_curves() {
    GovernorCurves c{"sun_shadows.json", "vive-90", 0.5, {}};
    c.knobs["shading_rate"] = {{"per pixel", "beyond 2 m", "all"}, {1.0, 0.9, 0.8}, {0.0, 0.001, 0.004}, "by hand"};
    return c;
}

std::string load_error(const std::string& text) {
    const fs::path file = fresh_file("bad");
    std::ofstream(file) << text;
    try {
        load_governor_curves(file);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

TEST(GovernorCurves, WhatIsSavedLoadsBackTheSame) {
    const fs::path file = fresh_file("round_trip");
    save_governor_curves(file, sample_curves());
    const GovernorCurves loaded = load_governor_curves(file);
    EXPECT_EQ(loaded.scene, "sun_shadows.json");
    EXPECT_EQ(loaded.hmd, "vive-90");
    EXPECT_DOUBLE_EQ(loaded.scale, 0.5);
    ASSERT_EQ(loaded.knobs.count("shading_rate"), 1u);
    const GovernorCurve& c = loaded.knobs.at("shading_rate");
    EXPECT_EQ(c.levels, (std::vector<std::string>{"per pixel", "beyond 2 m", "all"}));
    EXPECT_EQ(c.cost, (std::vector<double>{1.0, 0.9, 0.8}));
    EXPECT_EQ(c.error, (std::vector<double>{0.0, 0.001, 0.004}));
}

TEST(GovernorCurves, MergeReplacesOneKnobKeepsTheOthersAndRefusesAnotherScene) {
    const fs::path file = fresh_file("merge");
    save_governor_curves(file, sample_curves());
    const GovernorCurve resolution{{"1.00", "0.84"}, {1.0, 0.7}, {0.0, 0.003}, ""};
    const GovernorCurves merged = merge_governor_curve(file, {"sun_shadows.json", "vive-90", 0.5, {}}, "resolution", resolution);
    EXPECT_EQ(merged.knobs.size(), 2u);
    EXPECT_EQ(merged.knobs.at("resolution").cost, resolution.cost);
    EXPECT_EQ(merged.knobs.at("shading_rate").cost, sample_curves().knobs.at("shading_rate").cost);
    for (const GovernorCurves& other : {GovernorCurves{"shafts.json", "vive-90", 0.5, {}},
                                        GovernorCurves{"sun_shadows.json", "quest2-90", 0.5, {}},
                                        GovernorCurves{"sun_shadows.json", "vive-90", 1.0, {}}})
        EXPECT_THROW(merge_governor_curve(file, other, "resolution", resolution), InputError);
    EXPECT_NO_THROW(require_curves_match(merged, "f", "sun_shadows.json", "vive-90", 0.5));
}

TEST(GovernorCurves, BadFilesNameTheFileAndTheField) {
    const std::string head = R"({"scene": "s.json", "hmd": "h", "scale": 1, "knobs": {"resolution": )";
    const auto error_of = [&](const std::string& curve) { return load_error(head + curve + "}}"); };
    EXPECT_NE(error_of(R"({"levels": ["a"], "cost": [1], "error": [0], "colour": 1})").find("knobs.resolution.colour: unknown field"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"levels": ["a", "b"], "cost": [1], "error": [0, 1]})").find("differ in length"), std::string::npos);
    EXPECT_NE(error_of(R"({"levels": ["a", "b"], "cost": [0.9, 0.5], "error": [0, 1]})").find("level 0 is full quality"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"levels": ["a", "b"], "cost": [1, 0.5], "error": [0, -1]})").find("knobs.resolution.error[1]"),
              std::string::npos);
    EXPECT_NE(error_of(R"({"levels": ["a", "b"], "cost": [1, 0], "error": [0, 1]})").find("knobs.resolution.cost[1]"),
              std::string::npos);
    EXPECT_NE(load_error(R"({"scene": "s.json", "hmd": "h", "scale": 1})").find("missing required field \"knobs\""),
              std::string::npos);
    EXPECT_NE(load_error("{").find("curves.json: invalid JSON"), std::string::npos);
}

class LevelKnob final : public QualityKnob {
public:
    std::string name() const override { return "samples"; }
    int level_count() const override { return 3; }
    int level() const override { return level_; }
    void set_level(int level) override { level_ = level; }

private:
    int level_ = 0;
};

// A knob whose first step saves half the frame goes before the first resolution step (5 %
// for 0.01 RMSE) when its measured curve says so: at the model's factor (0.85 a step) the
// same error would be dearer per saving than the resolution's, and the fixed order never
// puts it first.
TEST(GovernorCurves, TheGovernorPlansByTheMeasuredKnobsCostsAndErrors) {
    LevelKnob knob;
    MeasuredKnob measured(knob, {"samples", {1.0, 0.5, 0.45}, {0.0, 0.025, 0.05}});
    BudgetGovernorConfig config;
    for (size_t i = 0; i < config.resolution_scales.size(); ++i) config.resolution_error.push_back(0.01 * double(i));
    config.resolution_cost.assign(config.resolution_scales.size(), 1.0);
    for (size_t i = 1; i < config.resolution_cost.size(); ++i) config.resolution_cost[i] = 1.0 - 0.05 * double(i);
    BudgetGovernor governor(config);
    governor.add_knob(measured);
    ASSERT_TRUE(governor.ordered_by_measured_trade());
    EXPECT_EQ(governor.ladder()[1], (JointLevels{0, 1}));
    governor.set_level(0, 1, "down one");
    EXPECT_EQ(knob.level(), 1);  // the measured knob turns the real one
    EXPECT_DOUBLE_EQ(governor.resolution_scale(), 1.0);

    config.plan_by_trade = false;
    BudgetGovernor fixed(config);
    fixed.add_knob(measured);
    EXPECT_FALSE(fixed.ordered_by_measured_trade());
    EXPECT_EQ(fixed.ladder()[1], (JointLevels{1, 0}));
}

TEST(GovernorCurves, AMeasuredKnobNeedsOneValuePerLevel) {
    LevelKnob knob;
    EXPECT_THROW(MeasuredKnob(knob, {"samples", {1.0, 0.5}, {0.0, 0.1}}), std::invalid_argument);
}

// The curves the project ships (replays/curves/) load, and have one value per level of the
// governor's knobs as they are today: a change to the resolution steps or the shading
// rate's levels that would leave them stale fails here, not in a user's replay.
TEST(GovernorCurves, TheShippedCurvesFitTheGovernorsLevels) {
    size_t files = 0;
    for (const auto& entry : fs::directory_iterator(fs::path(PARALLAX_SOURCE_DIR) / "replays/curves")) {
        if (entry.path().extension() != ".json") continue;
        ++files;
        const GovernorCurves curves = load_governor_curves(entry.path());
        ASSERT_EQ(curves.knobs.count("resolution"), 1u) << entry.path();
        EXPECT_EQ(curves.knobs.at("resolution").cost.size(), default_resolution_scales().size()) << entry.path();
        if (curves.knobs.count("shading_rate")) {
            EXPECT_EQ(curves.knobs.at("shading_rate").cost.size(), ShadingRateKnob::kPerVertexBeyond.size()) << entry.path();
        }
        const auto& error = curves.knobs.at("resolution").error;
        EXPECT_GT(error.back(), error[1]) << entry.path() << ": a quarter of the pixels is not worse than 0.84x?";
    }
    EXPECT_GE(files, 2u);
}

}  // namespace
}  // namespace parallax
