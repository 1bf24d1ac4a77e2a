#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "runtime/frame/budget_governor.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::count_missed;
using test::kMs;
using test::LoopRig;
using test::pixel_cost;
using test::ScriptedCost;

// Direction reversals in the change log: lower-then-raise or raise-then-lower.
int reversals(const std::vector<GovernorChange>& changes) {
    int count = 0;
    int previous_direction = 0;
    for (size_t i = 1; i < changes.size(); ++i) {
        const int direction = changes[i].level > changes[i - 1].level ? 1 : -1;
        if (previous_direction != 0 && direction != previous_direction) ++count;
        previous_direction = direction;
    }
    return count;
}

TEST(BudgetGovernor, ScalesStepGeometricallyFromFullToAQuarter) {
    const std::vector<double> scales = default_resolution_scales();
    ASSERT_EQ(scales.size(), 9u);
    EXPECT_DOUBLE_EQ(scales.front(), 1.0);
    EXPECT_DOUBLE_EQ(scales.back(), 0.25);
    for (size_t i = 1; i < scales.size(); ++i) {
        EXPECT_NEAR(scales[i] * scales[i] / (scales[i - 1] * scales[i - 1]), std::sqrt(0.5), 1e-9);
    }
    BudgetGovernorConfig flat;
    flat.resolution_scales = {1.0, 1.0};
    EXPECT_THROW(BudgetGovernor{flat}, std::invalid_argument);
}

TEST(BudgetGovernor, CostFarAboveBudgetConvergesToALevelThatFitsAndStays) {
    // Native resolution costs 40 ms of GPU at 90 Hz (budget 9.1 ms): like the issue's
    // 2-5 fps at native headset sizes.
    LoopRig rig(90.0, pixel_cost(1 * kMs, 1 * kMs, 40 * kMs));
    BudgetGovernor governor;
    const FrameLoopResult result = rig.run(90 * 20, &governor);

    const GovernorChange& settled = result.governor.back();
    EXPECT_GT(settled.level, 0);
    const double frame_ms = 2.0 + 40.0 * settled.resolution_scale * settled.resolution_scale;
    EXPECT_LE(frame_ms, 9.1 * 0.92);
    // Got there quickly (multi-level drop on a large overshoot), then no more changes.
    EXPECT_LE(result.governor.size(), 5u);
    EXPECT_LT(result.governor.back().frame, 90);
    EXPECT_EQ(reversals(result.governor), 0);
    EXPECT_EQ(count_missed(result, 90), 0);
    EXPECT_EQ(test::refreshes_without_new_frame(result, 90), 0);
    // And it is the best level that fits: one level up would exceed the lowering line.
    const double above_scale = default_resolution_scales()[static_cast<size_t>(settled.level - 1)];
    EXPECT_GT(2.0 + 40.0 * above_scale * above_scale, 9.1 * 0.78);
}

// Calibration frames (runtime/start_calibration.hpp: each level rendered once untimed, once
// timed, before the clock runs) take the descent out of the run. The governor judges each
// and lowers at once, so the loop starts at a level that fits and, with the pacer's first
// estimate the last calibration frame, misses nothing from frame 0. Started at full
// quality, the same load shows frames at 3 fps and misses before the first lowering.
TEST(BudgetGovernor, CalibrationFramesStartTheRunAtALevelThatFits) {
    const test::CostScript cost = pixel_cost(1 * kMs, 1 * kMs, 40 * kMs);
    auto frame_ns = [&cost](double scale) {
        const ScriptedCost c = cost(0, scale);
        return c.cpu_ns + c.gpu_ns;
    };
    LoopRig rig(90.0, cost);
    FrameLoopConfig config;
    config.max_frames = 180;
    const int64_t budget = frame_budget_ns(rig.display, config.pacer);
    BudgetGovernor governor;
    int64_t last = 0;
    for (int step = 0; step < 20; ++step) {
        last = frame_ns(governor.resolution_scale());
        if (!governor.observe_calibration(rig.clock.now_ns(), last, budget)) break;
    }
    EXPECT_GT(governor.level(), 0);
    EXPECT_LE(double(last), 0.92 * double(budget));
    ASSERT_GE(governor.changes().size(), 2u);
    for (const GovernorChange& change : governor.changes()) EXPECT_EQ(change.frame, 0);
    EXPECT_NE(governor.changes()[1].reason.find("calibration frame"), std::string::npos);
    const int start_level = governor.level();
    const size_t calibration_changes = governor.changes().size();

    config.pacer.initial_frame_time_ns = last;
    const FrameLoopResult calibrated = rig.run(config, &governor);
    EXPECT_EQ(count_missed(calibrated), 0);
    EXPECT_EQ(test::refreshes_without_new_frame(calibrated), 0);
    EXPECT_EQ(calibrated.governor.size(), calibration_changes);
    for (const FrameRecord& f : calibrated.frames) EXPECT_EQ(f.quality_level, start_level);

    LoopRig uncalibrated_rig(90.0, cost);
    BudgetGovernor uncalibrated_governor;
    const FrameLoopResult uncalibrated = uncalibrated_rig.run(180, &uncalibrated_governor);
    EXPECT_GT(count_missed(uncalibrated), 0);
    EXPECT_EQ(uncalibrated.frames.front().quality_level, 0);
}

// 60 s at 90 Hz where level 2 (scale 0.707) costs `factor` times the lowering line
// (92% of the budget), with +-2% frame-to-frame noise.
FrameLoopResult run_at_boundary(double factor) {
    const double line_ms = (1e3 / 90.0 - 2.0) * 0.92;
    const double per_pixel_ms = (line_ms * factor - 2.0) / 0.5;
    LoopRig rig(90.0, [per_pixel_ms](int64_t index, double scale) {
        const double noise = 0.02 * std::sin(static_cast<double>(index) * 0.7);
        const double gpu_ms = (per_pixel_ms * scale * scale + 1.0) * (1.0 + noise);
        return ScriptedCost{1 * kMs, static_cast<int64_t>(gpu_ms * 1e6)};
    });
    BudgetGovernorConfig config;
    config.initial_level = 2;
    BudgetGovernor governor(config);
    return rig.run(90 * 60, &governor);
}

TEST(BudgetGovernor, DoesNotOscillateWhenTheCostSitsAtTheBoundary) {
    // Just under the line: inside the hysteresis band, nothing changes for a minute.
    EXPECT_EQ(run_at_boundary(0.97).governor.size(), 1u);
    // On the line, the noise crosses it back and forth: at most one step, never back.
    const FrameLoopResult on_line = run_at_boundary(1.0);
    EXPECT_LE(on_line.governor.size(), 2u);
    EXPECT_EQ(reversals(on_line.governor), 0);
    // Just over: one step down within the first second, then it stays there for the
    // minute, although the level above is only a few percent over.
    const FrameLoopResult over = run_at_boundary(1.03);
    ASSERT_EQ(over.governor.size(), 2u);
    EXPECT_EQ(over.governor[1].level, 3);
    EXPECT_LT(over.governor[1].frame, 90);
    EXPECT_EQ(count_missed(over, 90), 0);
}

TEST(BudgetGovernor, IgnoresAOneOffSpike) {
    LoopRig rig(90.0, [](int64_t index, double) {
        return ScriptedCost{1 * kMs, (index == 300 ? 18 : 6) * kMs};
    });
    BudgetGovernor governor;
    EXPECT_EQ(rig.run(600, &governor).governor.size(), 1u);
}

TEST(BudgetGovernor, RaisesAgainWhenHeadroomReturns) {
    // Heavy for the first 5 s, then 6x cheaper: it should climb back to full quality.
    LoopRig rig(90.0, [](int64_t index, double scale) {
        const double full_ms = index < 450 ? 24.0 : 4.0;
        return ScriptedCost{1 * kMs, static_cast<int64_t>((0.5 + full_ms * scale * scale) * 1e6)};
    });
    BudgetGovernor governor;
    const FrameLoopResult result = rig.run(90 * 20, &governor);
    EXPECT_EQ(governor.level(), 0);
    EXPECT_EQ(reversals(result.governor), 1);  // down, then up: no back and forth
    for (const GovernorChange& change : result.governor) EXPECT_FALSE(change.reason.empty());
    // Raising waits for sustained headroom (1 s), so the climb takes a while.
    EXPECT_GT(result.governor.back().frame, 450 + 90);
    EXPECT_EQ(count_missed(result, 90), 0);
}

// Most of this frame does not scale with the pixels (7 of 9 ms at full size), so the model
// (cost ∝ scale²) says the one step, 1.0 → 0.5, saves 75% where it saves 16%. Full size is
// over the lowering line (9.5 of a 9.11 ms budget): it lowers at once. Lighter from 15 s
// on, long after its measurement of full size has gone stale: full size would now fit
// (6.35 ms, under the raising line of 7.1), but by the model alone it would cost 4× the
// current frame and the governor would never raise; having measured the step as it ran, it
// predicts it within a few percent and raises.
TEST(BudgetGovernor, RaisesByTheStepCostItMeasuredAsItRanNotByTheModel) {
    LoopRig rig(90.0, [](int64_t index, double scale) {
        const double load = index < 90 * 15 ? 1.0 : 0.65;
        return ScriptedCost{kMs / 2, static_cast<int64_t>(load * (7.0 + 2.0 * scale * scale) * 1e6)};
    });
    BudgetGovernorConfig config;
    config.resolution_scales = {1.0, 0.5};
    BudgetGovernor governor(config);
    EXPECT_FALSE(governor.measured_step_ratio(0));
    const FrameLoopResult result = rig.run(90 * 25, &governor);
    ASSERT_GE(result.governor.size(), 3u);
    EXPECT_EQ(result.governor[1].level, 1);
    EXPECT_LT(result.governor[1].frame, 90);
    ASSERT_TRUE(governor.measured_step_ratio(0));
    // (7.5 + 0.5) / (9 + 0.5): the true ratio, not the model's 0.25.
    EXPECT_NEAR(*governor.measured_step_ratio(0), 8.0 / 9.5, 0.03);
    EXPECT_EQ(governor.level(), 0);
    EXPECT_GT(result.governor.back().frame, 90 * 15);
    EXPECT_EQ(reversals(result.governor), 1);
}

TEST(BudgetGovernor, LogsEveryChangeStartingWithTheInitialLevel) {
    BudgetGovernor governor;
    ASSERT_EQ(governor.changes().size(), 1u);
    EXPECT_EQ(governor.changes()[0].frame, 0);
    EXPECT_EQ(governor.changes()[0].level, 0);
    EXPECT_DOUBLE_EQ(governor.changes()[0].resolution_scale, 1.0);
    governor.set_level(7, 3, "forced");
    ASSERT_EQ(governor.changes().size(), 2u);
    EXPECT_EQ(governor.changes()[1].frame, 7);
    EXPECT_EQ(governor.changes()[1].level, 3);
    EXPECT_DOUBLE_EQ(governor.changes()[1].resolution_scale, default_resolution_scales()[3]);
    EXPECT_EQ(governor.changes()[1].reason, "forced");
}

class SampleKnob final : public QualityKnob {
public:
    std::string name() const override { return "ao_samples"; }
    int level_count() const override { return 3; }  // 16, 8, 4 samples
    int level() const override { return level_; }
    void set_level(int level) override { level_ = level; }

private:
    int level_ = 0;
};

TEST(BudgetGovernor, KnobsAreLoweredOnlyAfterTheResolutionFloor) {
    SampleKnob knob;
    BudgetGovernor governor;
    governor.add_knob(knob);
    EXPECT_EQ(governor.level_count(), 9 + 2);
    governor.set_level(0, 8, "floor");
    EXPECT_DOUBLE_EQ(governor.resolution_scale(), 0.25);
    EXPECT_EQ(knob.level(), 0);
    governor.set_level(1, 10, "all the way");
    EXPECT_DOUBLE_EQ(governor.resolution_scale(), 0.25);
    EXPECT_EQ(knob.level(), 2);
    governor.set_level(2, 0, "back");
    EXPECT_EQ(knob.level(), 0);
}

TEST(BudgetGovernor, GoesOnToKnobsWhenTheFloorIsNotEnough) {
    SampleKnob knob;
    BudgetGovernor governor;
    governor.add_knob(knob);
    // 12 ms even at a quarter resolution, against a 9.1 ms budget.
    const int64_t budget = 9'111'111 - 2 * kMs;
    for (int64_t i = 0; i < 2'000; ++i) {
        const int64_t cost = static_cast<int64_t>(12e6 * std::pow(0.8, knob.level()));
        governor.observe(i, i * 11'111'111, cost, budget);
    }
    EXPECT_GE(governor.level(), 9);
    EXPECT_GE(knob.level(), 1);
}

// Hold times are wall time: observing at 60 or 120 Hz raises after the same delay.
double first_raise_after_ms(double refresh_hz) {
    BudgetGovernorConfig config;
    config.initial_level = 4;
    BudgetGovernor governor(config);
    const int64_t period = static_cast<int64_t>(1e9 / refresh_hz);
    const int64_t budget = period - 2 * kMs;
    for (int64_t i = 0; i < static_cast<int64_t>(refresh_hz * 5); ++i) {
        const int64_t now = i * period;
        const double scale = governor.resolution_scale();
        const int64_t cost = static_cast<int64_t>(0.1 * static_cast<double>(budget) * scale * scale * 4.0);
        if (governor.observe(i, now, cost, budget)) return static_cast<double>(now) * 1e-6;
    }
    return -1.0;
}

TEST(BudgetGovernor, RaiseHoldIsTheSameWallTimeAt60And120Hz) {
    const double at60 = first_raise_after_ms(60.0);
    const double at120 = first_raise_after_ms(120.0);
    ASSERT_GT(at60, 0.0);
    ASSERT_GT(at120, 0.0);
    EXPECT_NEAR(at60, at120, 1e3 / 60.0 * 4);  // sample-count floors differ by a few frames
    EXPECT_GE(at60, 1'000.0);
}

}  // namespace
}  // namespace parallax
