#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "runtime/frame/exp_smoothing.hpp"
#include "runtime/frame/frame_pacer.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::constant_cost;
using test::count_missed;
using test::kMs;
using test::LoopRig;
using test::refreshes_without_new_frame;
using test::ScriptedCost;

TEST(FramePacer, SteadyLoadHitsEveryRefreshAndFinishesJustBeforeTheDeadline) {
    LoopRig rig(90.0, constant_cost(2 * kMs, 3 * kMs));
    const FrameLoopResult result = rig.run(900);
    ASSERT_EQ(result.frames.size(), 900u);
    EXPECT_EQ(count_missed(result), 0);
    EXPECT_EQ(refreshes_without_new_frame(result), 0);
    for (size_t i = 10; i < result.frames.size(); ++i) {
        const FrameRecord& f = result.frames[i];
        EXPECT_EQ(f.display_ns, f.predicted_display_ns);
        // Complete one minimum margin (2 ms) before the vsync, to within a microsecond once
        // the estimate has converged: no latency is wasted waiting for the refresh.
        EXPECT_NEAR(static_cast<double>(f.vsync_ns - f.ready_ns), 2e6, 1e3) << "frame " << i;
        EXPECT_EQ(f.pose_sample_ns, f.wake_ns + 2 * kMs);  // right after the pose-free CPU work
    }
}

TEST(FramePacer, PredictedDisplayTimeIsTheMidPointOfTheTargetRefresh) {
    LoopRig rig(90.0, constant_cost(1 * kMs, 1 * kMs));
    const FrameLoopResult result = rig.run(20);
    for (const FrameRecord& f : result.frames) {
        EXPECT_EQ(f.predicted_display_ns, f.vsync_ns + 2 * kMs + rig.period() / 2);
    }
}

TEST(FramePacer, StepInCostIsAbsorbedWithinAFewFrames) {
    LoopRig rig(90.0, [](int64_t index, double) {
        return index < 300 ? ScriptedCost{2 * kMs, 2 * kMs} : ScriptedCost{3 * kMs, 5 * kMs};
    });
    const FrameLoopResult result = rig.run(900);
    EXPECT_EQ(count_missed(result, 0), count_missed(result, 300));  // nothing before the step
    EXPECT_LE(count_missed(result, 300), 1);
    EXPECT_EQ(count_missed(result, 303), 0);
    EXPECT_EQ(refreshes_without_new_frame(result, 303), 0);
    // And it settles back to finishing one minimum margin before the deadline.
    const FrameRecord& late = result.frames.back();
    EXPECT_NEAR(static_cast<double>(late.vsync_ns - late.ready_ns), 2e6, 0.2e6);
}

TEST(FramePacer, OneOffSpikeMissesExactlyOneRefreshAndRecovers) {
    LoopRig rig(90.0, [](int64_t index, double) {
        return index == 300 ? ScriptedCost{3 * kMs, 11 * kMs} : ScriptedCost{2 * kMs, 2 * kMs};
    });
    const FrameLoopResult result = rig.run(600);
    EXPECT_EQ(count_missed(result), 1);
    EXPECT_TRUE(result.frames[300].missed);
    EXPECT_EQ(refreshes_without_new_frame(result), 1);
    // Dropped to the next refresh, and the next frame went to the one after: not queued
    // behind the late frame for the same refresh.
    EXPECT_EQ(result.frames[300].vsync_ns, result.frames[299].vsync_ns + 2 * rig.period());
    EXPECT_EQ(result.frames[301].vsync_ns, result.frames[300].vsync_ns + rig.period());
    for (size_t i = 1; i < result.frames.size(); ++i) {
        ASSERT_GT(result.frames[i].vsync_ns, result.frames[i - 1].vsync_ns);
    }
}

TEST(FramePacer, MarginGrowsOnAMissAndDecaysBackToTheMinimum) {
    LoopRig rig(90.0, [](int64_t index, double) {
        return index == 100 ? ScriptedCost{4 * kMs, 12 * kMs} : ScriptedCost{2 * kMs, 2 * kMs};
    });
    const FrameLoopResult result = rig.run(90 * 8);
    const double before = result.frames[99].margin_ms;
    EXPECT_NEAR(before, 2.0, 1e-3);
    const double after = result.frames[101].margin_ms;
    EXPECT_GT(after, before + 1.0);  // grows at once, by more than the 1 ms step
    // Decays slowly and monotonically, back to the minimum within a few seconds.
    for (size_t i = 102; i < result.frames.size(); ++i) {
        EXPECT_LE(result.frames[i].margin_ms, result.frames[i - 1].margin_ms + 1e-6);
    }
    EXPECT_GT(result.frames[110].margin_ms, 2.0 + 0.5 * (after - 2.0));  // not in a few frames
    EXPECT_NEAR(result.frames.back().margin_ms, 2.0, 0.05);
}

TEST(FramePacer, SlowFramesRunAtAnIntegerFractionOfTheRefreshWithoutMissing) {
    // 30 ms at 90 Hz (no governor): every third refresh, each frame on time.
    LoopRig rig(90.0, constant_cost(10 * kMs, 20 * kMs));
    const FrameLoopResult result = rig.run(100);
    EXPECT_EQ(count_missed(result, 5), 0);
    for (size_t i = 6; i < result.frames.size(); ++i) {
        EXPECT_EQ(result.frames[i].vsync_ns - result.frames[i - 1].vsync_ns, 3 * rig.period());
    }
}

TEST(FramePacer, ContractIsEnforced) {
    ManualClock clock;
    SimulatedDisplay display(simulated_display_config(90.0, 2.0), clock);
    FramePacer pacer(display, clock);
    EXPECT_THROW(pacer.begin_frame(), std::logic_error);
    EXPECT_THROW(pacer.end_frame({}), std::logic_error);
    pacer.wait_frame();
    EXPECT_THROW(pacer.wait_frame(), std::logic_error);
    pacer.begin_frame();
    EXPECT_NO_THROW(pacer.end_frame({}));
}

TEST(FramePacer, PredictHasNoSideEffects) {
    ManualClock clock(123 * kMs);
    SimulatedDisplay display(simulated_display_config(90.0, 2.0), clock);
    FramePacer pacer(display, clock);
    const FrameTiming a = pacer.predict(clock.now_ns());
    const FrameTiming b = pacer.predict(clock.now_ns());
    EXPECT_EQ(a.predicted_display_ns, b.predicted_display_ns);
    EXPECT_EQ(a.frame_id, b.frame_id);
    EXPECT_EQ(pacer.wait_frame().predicted_display_ns, a.predicted_display_ns);
}

// Frame-rate independence: the same scripted history in wall time gives the same
// behaviour in wall time at every refresh rate.
struct Trajectory {
    std::vector<int64_t> t_ns;  // since the event
    std::vector<double> estimate_ns;
    std::vector<double> miss_margin_ns;
};

// Frames cost 3 ms until `event_ns`, then 5 ms; with `force_miss`, the first frame after
// the event overruns its deadline by 1 ms instead.
Trajectory run_pacer(double refresh_hz, bool force_miss) {
    ManualClock clock(LoopRig::kStartNs);
    SimulatedDisplay display(simulated_display_config(refresh_hz, 2.0), clock);
    FramePacer pacer(display, clock);
    const int64_t event_ns = LoopRig::kStartNs + 2'000 * kMs;
    Trajectory trajectory;
    bool missed_once = false;
    while (clock.now_ns() < event_ns + 4'000 * kMs) {
        const FrameTiming timing = pacer.wait_frame();
        pacer.begin_frame();
        const bool after = clock.now_ns() >= event_ns;
        int64_t cost = after && !force_miss ? 5 * kMs : 3 * kMs;
        if (after && force_miss && !missed_once) {
            cost = timing.deadline_ns - clock.now_ns() + 1 * kMs;
            missed_once = true;
        }
        clock.advance(cost);
        pacer.end_frame({cost, 0});
        if (after) {
            trajectory.t_ns.push_back(clock.now_ns() - event_ns);
            trajectory.estimate_ns.push_back(static_cast<double>(pacer.frame_time_estimate_ns()));
            trajectory.miss_margin_ns.push_back(pacer.miss_margin_ns());
        }
    }
    return trajectory;
}

// First time since the event at which `values` crossed `threshold` (rising or falling).
double crossing_ms(const std::vector<int64_t>& t_ns, const std::vector<double>& values,
                   double threshold, bool rising) {
    for (size_t i = 0; i < values.size(); ++i) {
        if (rising ? values[i] >= threshold : values[i] <= threshold) {
            return static_cast<double>(t_ns[i]) * 1e-6;
        }
    }
    return -1.0;
}

TEST(FramePacer, CostSmoothingRespondsInTheSameWallTimeAt60And90And120Hz) {
    std::vector<double> times;
    for (double hz : {60.0, 90.0, 120.0}) {
        const Trajectory trajectory = run_pacer(hz, false);
        times.push_back(crossing_ms(trajectory.t_ns, trajectory.estimate_ns, 4.8e6, true));
        ASSERT_GT(times.back(), 0.0) << hz;
    }
    // 90% of a 2 ms step, 2.3 time constants: ~115 ms at every rate. The only difference
    // left is where the frames fall, less than one 60 Hz period.
    for (double t : times) {
        EXPECT_NEAR(t, times[1], 1e3 / 60.0);
        EXPECT_NEAR(t, 115.0, 20.0);
    }
}

TEST(FramePacer, MissMarginDecaysInTheSameWallTimeAt60And90And120Hz) {
    std::vector<double> times;
    for (double hz : {60.0, 90.0, 120.0}) {
        const Trajectory trajectory = run_pacer(hz, true);
        size_t peak = 0;
        for (size_t i = 0; i < trajectory.miss_margin_ns.size(); ++i) {
            if (trajectory.miss_margin_ns[i] > trajectory.miss_margin_ns[peak]) peak = i;
        }
        const double peak_ns = trajectory.miss_margin_ns[peak];
        EXPECT_NEAR(peak_ns, 2e6, 1e4) << hz;  // 1 ms late + 1 ms step, whatever the rate
        const double decayed = crossing_ms(trajectory.t_ns, trajectory.miss_margin_ns,
                                           peak_ns * std::exp(-1.0), false);
        ASSERT_GT(decayed, 0.0);
        times.push_back(decayed - static_cast<double>(trajectory.t_ns[peak]) * 1e-6);
    }
    // One time constant (1 s) after the miss, at every rate.
    for (double t : times) EXPECT_NEAR(t, 1'000.0, 1e3 / 60.0);
}

TEST(ExpSmoothing, MatchesMonadosPerFrameAlphaAt90Hz) {
    const double tau = tau_for_per_frame_alpha(0.8, 1e9 / 90.0);
    EXPECT_NEAR(tau, 49.8e6, 0.1e6);
    EXPECT_NEAR(retained_weight(11'111'111, 50e6), 0.8, 0.002);
}

}  // namespace
}  // namespace parallax
