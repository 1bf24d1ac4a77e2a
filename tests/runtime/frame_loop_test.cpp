#include <gtest/gtest.h>

#include <cstring>
#include <stdexcept>

#include "runtime/frame/frame_loop.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::constant_cost;
using test::kMs;
using test::LoopRig;
using test::ScriptedCost;

TEST(FrameLoop, CallsTheWorkInOrderWithThePoseSampledAfterThePoseFreeWork) {
    LoopRig rig(90.0, constant_cost(3 * kMs, 2 * kMs));
    const FrameLoopResult result = rig.run(3);
    const char* expected[] = {"cpu", "sample", "predict", "render", "present"};
    ASSERT_EQ(rig.work.calls.size(), 15u);
    for (size_t i = 0; i < rig.work.calls.size(); ++i) {
        EXPECT_STREQ(rig.work.calls[i], expected[i % 5]) << i;
    }
    for (size_t i = 0; i < result.frames.size(); ++i) {
        const FrameRecord& f = result.frames[i];
        EXPECT_EQ(f.pose_sample_ns, f.wake_ns + 3 * kMs);
        EXPECT_EQ(rig.work.pose_times[i], f.pose_sample_ns);
        EXPECT_EQ(rig.work.predict_times[i], f.predicted_display_ns);  // predicted to display
        EXPECT_EQ(rig.work.shown[i].display_ns, f.display_ns);
        EXPECT_DOUBLE_EQ(f.cpu_ms, 3.0);
        EXPECT_DOUBLE_EQ(f.gpu_ms, 2.0);
        EXPECT_DOUBLE_EQ(f.frame_ms, 5.0);
        EXPECT_NEAR(f.prediction_error_deg,
                    0.05 * static_cast<double>(f.display_ns - f.pose_sample_ns) * 1e-6, 1e-12);
    }
    EXPECT_EQ(rig.work.contexts[1].run_start_ns, LoopRig::kStartNs);
}

TEST(FrameLoop, StopsAtTheRequestedDuration) {
    LoopRig rig(90.0, constant_cost(1 * kMs, 1 * kMs));
    FrameLoopConfig config;
    config.duration_ns = 1'000 * kMs;
    int callbacks = 0;
    config.on_frame = [&](const FrameRecord&) { ++callbacks; };
    FrameLoop loop(rig.clock, rig.display, rig.work, nullptr, config);
    const FrameLoopResult result = loop.run();
    EXPECT_NEAR(static_cast<double>(result.frames.size()), 90.0, 1.0);
    EXPECT_EQ(callbacks, static_cast<int>(result.frames.size()));
    for (const FrameRecord& f : result.frames) {
        EXPECT_LT(f.predicted_display_ns - result.start_ns, config.duration_ns);
    }
}

TEST(FrameLoop, NeedsAStopCondition) {
    LoopRig rig(90.0, constant_cost(1 * kMs, 1 * kMs));
    EXPECT_THROW(FrameLoop(rig.clock, rig.display, rig.work, nullptr, FrameLoopConfig{}),
                 std::invalid_argument);
}

TEST(FrameLoop, BudgetIsThePeriodLessTheMinimumMargin) {
    LoopRig rig(90.0, constant_cost(1 * kMs, 1 * kMs));
    FrameLoopConfig config;
    config.max_frames = 1;
    FrameLoop loop(rig.clock, rig.display, rig.work, nullptr, config);
    EXPECT_EQ(loop.frame_budget_ns(), rig.period() - 2 * kMs);
}

// Offline: a frame per refresh at exactly the targeted display times, identical whatever
// the frames cost, and nothing ever waits.
FrameLoopResult run_offline(test::CostScript script, int64_t* clock_advanced_ns) {
    LoopRig rig(90.0, std::move(script));
    BudgetGovernorConfig governor_config;
    governor_config.initial_level = 2;
    BudgetGovernor governor(governor_config);
    const int64_t before = rig.clock.now_ns();
    FrameLoopResult result = rig.run(200, &governor, FrameLoopMode::offline);
    *clock_advanced_ns = rig.clock.now_ns() - before;
    return result;
}

TEST(FrameLoop, OfflineIsDeterministicAndOnePerRefresh) {
    int64_t cheap_elapsed = 0;
    int64_t costly_elapsed = 0;
    const FrameLoopResult cheap = run_offline(constant_cost(1 * kMs, 1 * kMs), &cheap_elapsed);
    const FrameLoopResult costly = run_offline(
        [](int64_t index, double) {
            return ScriptedCost{(index % 7) * kMs, (index % 3 == 0 ? 40 : 5) * kMs};
        },
        &costly_elapsed);
    ASSERT_EQ(cheap.frames.size(), 200u);
    ASSERT_EQ(costly.frames.size(), 200u);
    const int64_t period = cheap.refresh_period_ns;
    for (size_t i = 0; i < cheap.frames.size(); ++i) {
        const FrameRecord& a = cheap.frames[i];
        const FrameRecord& b = costly.frames[i];
        EXPECT_EQ(a.pose_sample_ns, b.pose_sample_ns);
        EXPECT_EQ(a.predicted_display_ns, b.predicted_display_ns);
        EXPECT_EQ(a.display_ns, a.predicted_display_ns);
        EXPECT_EQ(a.quality_level, 2);
        EXPECT_EQ(a.resolution_scale, b.resolution_scale);
        EXPECT_FALSE(b.missed);
        // The latency of a frame whose work took one period: period + 2 ms + half a period.
        EXPECT_EQ(a.display_ns - a.pose_sample_ns, period + 2 * kMs + period / 2);
        if (i > 0) {
            EXPECT_EQ(a.display_ns - cheap.frames[i - 1].display_ns, period);
        }
    }
    EXPECT_GE(cheap.frames[0].pose_sample_ns, 0);
    EXPECT_EQ(cheap.start_ns, 0);
    // Only the work moved the clock: no sleeping between frames.
    EXPECT_EQ(cheap_elapsed, 200 * 2 * kMs);
    // The governor's level is kept as it was: no changes logged beyond the initial one.
    EXPECT_EQ(costly.governor.size(), 1u);
}

}  // namespace
}  // namespace parallax
