// Divisor lock (cadence_lock.hpp) on the fake clock with scripted costs: when the quality
// floor cannot make every refresh the loop shows each frame for exactly N refreshes, with
// display times predicted for the mid-point of those N; it unlocks with hysteresis; and the
// report's cadence figures count what the panel showed. Deterministic: no real time.
#include <gtest/gtest.h>

#include <cstdio>

#include "runtime/frame/cadence_lock.hpp"
#include "runtime/frame/replay_report.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::constant_cost;
using test::CostScript;
using test::kMs;
using test::LoopRig;
using test::ScriptedCost;

// Frame times spread evenly over [lowest, highest) ms in a fixed pseudo-random order (the
// same every run).
CostScript noisy_ms(int64_t lowest, int64_t highest) {
    return [lowest, highest](int64_t index, double) {
        uint64_t x = static_cast<uint64_t>(index) * 6364136223846793005ull + 1442695040888963407ull;
        x ^= x >> 33;
        x *= 0xff51afd7ed558ccdull;
        x ^= x >> 33;
        return ScriptedCost{0, lowest * kMs + static_cast<int64_t>(x % static_cast<uint64_t>((highest - lowest) * kMs))};
    };
}

// 9 to 17 ms: a mean of 13 ms against a 9.1 ms budget and an 11.1 ms refresh at 90 Hz; at
// fixed quality (its own floor) nothing can make every refresh, and the pacer alone lands
// frames on one refresh or two as each happens to fit.
CostScript noisy_9_to_17_ms() { return noisy_ms(9, 17); }

FrameLoopConfig frames(int64_t n, bool lock = true) {
    FrameLoopConfig config;
    config.max_frames = n;
    config.cadence.enabled = lock;
    return config;
}

// The first frame scheduled with the divisor the lock ended at.
size_t first_locked(const FrameLoopResult& r) {
    for (size_t i = 0; i < r.frames.size(); ++i)
        if (r.frames[i].divisor > 1) return i;
    return r.frames.size();
}

std::vector<FrameRecord> from(const FrameLoopResult& r, size_t first) {
    return {r.frames.begin() + static_cast<std::ptrdiff_t>(first), r.frames.end()};
}

TEST(CadenceLock, LocksToHalfTheRefreshWhenTheFloorCannotMakeEveryRefresh) {
    LoopRig rig(90.0, noisy_9_to_17_ms());
    const FrameLoopResult r = rig.run(frames(300));  // no governor: fixed quality is the floor
    ASSERT_EQ(r.cadence.size(), 2u) << "one lock, never released";
    EXPECT_EQ(r.cadence[1].divisor, 2);
    // The lock waits for 100 ms of measured frames over the line (about 10 frames), no more.
    EXPECT_GE(r.cadence[1].frame, 5);
    EXPECT_LE(r.cadence[1].frame, 20);

    const size_t locked = first_locked(r);
    ASSERT_EQ(locked, static_cast<size_t>(r.cadence[1].frame) + 1);
    const int64_t period = rig.period();
    for (size_t i = locked; i < r.frames.size(); ++i) {
        const FrameRecord& f = r.frames[i];
        EXPECT_EQ(f.divisor, 2) << "frame " << i;
        EXPECT_FALSE(f.missed) << "frame " << i;
        // Shown for refreshes v and v + P: predicted for the middle of both, 2 ms latency.
        EXPECT_EQ(f.predicted_display_ns, f.vsync_ns + 2 * kMs + period) << "frame " << i;
        EXPECT_EQ(f.display_ns, f.predicted_display_ns) << "frame " << i;
        if (i > locked) {
            EXPECT_EQ(f.vsync_ns - r.frames[i - 1].vsync_ns, 2 * period) << "frame " << i;
        }
        // The pacer wakes for the locked refresh: the frame completes before its vsync
        // with the margin (and does not start as soon as the last one was done).
        EXPECT_LE(f.ready_ns, f.vsync_ns) << "frame " << i;
        EXPECT_GT(f.wake_ns, r.frames[i - 1].ready_ns) << "frame " << i;
    }
    const ReplaySummary s = summarize(from(r, locked), period);
    EXPECT_EQ(s.irregular_repeats, 0);
    EXPECT_EQ(s.cadence_changes, 0);
    EXPECT_NEAR(s.refreshes_without_new_frame_pct, 100.0 * double(s.refreshes - int64_t(s.frames_per_divisor.at(2))) /
                                                       double(s.refreshes), 1e-9);
    EXPECT_NEAR(s.refreshes_without_new_frame_pct, 50.0, 100.0 / double(s.refreshes));
}

// 18 to 34 ms (the 640×720 replay's floor on this machine: docs/performance.md) locks to
// 1/4. The frames' own spread (3 MAD, about 12 ms) is more than half a refresh (5.6 ms):
// capped there, the pacer woke too late for the slow ones and each missed its slot, an
// irregular repeat (5–8 frames in that replay's 10 s). Locked, the cap is half the N
// refreshes a frame is shown for.
TEST(CadenceLock, ALockedFramesMarginCoversItsOwnSpreadNotHalfARefresh) {
    LoopRig rig(90.0, noisy_ms(18, 34));
    const FrameLoopResult r = rig.run(frames(900));
    const size_t locked = first_locked(r);
    ASSERT_LT(locked, 40u);
    ASSERT_EQ(r.frames.back().divisor, 4);
    // A few frames after the lock for the margin to learn the spread at its new cap.
    EXPECT_EQ(test::count_missed(r, static_cast<int64_t>(locked) + 10), 0);
    const double half_refresh_ms = 0.5 * double(rig.period()) / 1e6;
    EXPECT_GT(r.frames.back().margin_ms, half_refresh_ms);
    EXPECT_LE(r.frames.back().margin_ms, 4 * half_refresh_ms);
    const ReplaySummary s = summarize(from(r, locked + 10), rig.period());
    EXPECT_EQ(s.irregular_repeats, 0);
}

// 22 ms frames with a 31 ms one every 20th: a tail that a margin of 3 MAD (about 3 ms
// here) does not cover, as this machine's frame times have (docs/performance.md, "The
// lock's margin"). Locked to 1/3 (budget 31.3 ms at 90 Hz) every frame fits its slot, so
// none may miss: under a lock the pacer starts a frame with the whole cap as its margin
// (N refreshes / 2), and a frame's only cost of starting early is an older pose.
TEST(CadenceLock, ALockedFrameStartsWithTheWholeMarginSoATailFrameKeepsItsSlot) {
    LoopRig rig(90.0, [](int64_t index, double) { return ScriptedCost{0, (index % 20 == 19 ? 31 : 22) * kMs}; });
    const FrameLoopResult r = rig.run(frames(600));
    const size_t locked = first_locked(r);
    ASSERT_LT(locked, 30u);
    ASSERT_EQ(r.frames.back().divisor, 3);
    EXPECT_EQ(test::count_missed(r, static_cast<int64_t>(locked) + 1), 0);
    const ReplaySummary s = summarize(from(r, locked + 1), rig.period());
    EXPECT_EQ(s.irregular_repeats, 0);
    EXPECT_NEAR(r.frames.back().margin_ms, 1.5 * double(rig.period()) / 1e6, 1e-3);

    // The learned margin (`--locked-margin learned`) misses the tail frames' slots.
    FrameLoopConfig learned = frames(600);
    learned.pacer.locked_margin_is_cap = false;
    LoopRig learned_rig(90.0, [](int64_t index, double) { return ScriptedCost{0, (index % 20 == 19 ? 31 : 22) * kMs}; });
    const FrameLoopResult l = learned_rig.run(learned);
    EXPECT_GT(test::count_missed(l, static_cast<int64_t>(first_locked(l)) + 1), 10);
    EXPECT_LT(l.frames.back().margin_ms, r.frames.back().margin_ms);
}

// The replay's calibrated start times frames at the floor before the loop when the floor
// misses the budget (runtime/start_calibration.hpp); the lock judges their mean and spread
// before frame 0, so the run has no unlocked frames at all. 20–30 ms frames at 90 Hz:
// calibration frames with mean 23.6 ms and 2.9 ms MAD hold 29.4 ms, under 1/3's 31.3.
TEST(CadenceLock, CalibrationFramesAtTheFloorLockBeforeFrameZero) {
    FrameLoopConfig config = frames(300);
    config.floor_calibration_ns = {20 * kMs, 22 * kMs, 25 * kMs, 30 * kMs, 21 * kMs};
    config.pacer.initial_frame_time_ns = 21 * kMs;  // the last calibration frame, as the replay seeds it
    LoopRig rig(90.0, noisy_ms(20, 30));
    const FrameLoopResult r = rig.run(config);
    ASSERT_GE(r.cadence.size(), 2u);
    EXPECT_EQ(r.cadence[1].frame, 0);
    EXPECT_EQ(r.cadence[1].divisor, 3);
    EXPECT_NE(r.cadence[1].reason.find("calibration"), std::string::npos) << r.cadence[1].reason;
    EXPECT_EQ(r.frames.front().divisor, 3);
    EXPECT_EQ(test::count_missed(r), 0);
    EXPECT_EQ(summarize(r.frames, rig.period()).irregular_repeats, 0);

    // Frames that fit one refresh lock nothing; without calibration frames the same load
    // runs unlocked until the lock's hold has passed, and lands on irregular refreshes.
    config.floor_calibration_ns = {8 * kMs, 8 * kMs, 8 * kMs, 8 * kMs, 8 * kMs};
    LoopRig fits(90.0, noisy_ms(20, 30));
    EXPECT_EQ(fits.run(config).frames.front().divisor, 1);
    config.floor_calibration_ns.clear();
    LoopRig uncalibrated(90.0, noisy_ms(20, 30));
    const FrameLoopResult u = uncalibrated.run(config);
    EXPECT_EQ(u.frames.front().divisor, 1);
    EXPECT_GT(summarize(u.frames, rig.period()).irregular_repeats, 0);
}

TEST(CadenceLock, WithoutItTheSameLoadLandsOnIrregularRefreshes) {
    LoopRig rig(90.0, noisy_9_to_17_ms());
    const FrameLoopResult r = rig.run(frames(300, /*lock=*/false));
    EXPECT_EQ(r.cadence.size(), 1u);
    EXPECT_EQ(first_locked(r), r.frames.size());
    const ReplaySummary s = summarize(from(r, 20), rig.period());
    // Some frames get one refresh, others two: repeats a lock would not have, every one a
    // change of cadence the eye sees as judder.
    EXPECT_GE(s.irregular_repeats, 10) << s.refreshes << " refreshes";
    EXPECT_GE(s.cadence_changes, 10);
    std::printf("unlocked: %lld irregular repeats, %lld cadence changes in %lld refreshes\n",
                static_cast<long long>(s.irregular_repeats), static_cast<long long>(s.cadence_changes),
                static_cast<long long>(s.refreshes));
    EXPECT_EQ(s.irregular_repeats, s.refreshes_without_new_frame);
}

TEST(CadenceLock, NeverLocksWhileTheGovernorCanStillLowerQuality) {
    // 20 ms at full resolution, cost with the pixels: the governor's scale fixes it.
    LoopRig rig(90.0, test::pixel_cost(0, 1 * kMs, 19 * kMs));
    BudgetGovernor governor;
    const FrameLoopResult r = rig.run(frames(600), &governor);
    EXPECT_GT(r.governor.size(), 1u);
    EXPECT_EQ(r.cadence.size(), 1u) << r.cadence.back().reason;
}

TEST(CadenceLock, LocksOnceTheGovernorsFloorIsStillTooSlow) {
    // 12 ms of fixed cost that no resolution removes, plus pixels.
    LoopRig rig(90.0, test::pixel_cost(0, 12 * kMs, 19 * kMs));
    BudgetGovernor governor;
    const FrameLoopResult r = rig.run(frames(600), &governor);
    ASSERT_GE(r.cadence.size(), 2u);
    const int floor = governor.level_count() - 1;
    // Every frame before the lock's decision that could still be lowered was not at the floor.
    const int64_t decided = r.cadence[1].frame;
    EXPECT_EQ(r.frames[static_cast<size_t>(decided)].quality_level, floor);
    EXPECT_EQ(r.cadence[1].divisor, 2);
    EXPECT_FALSE(r.frames.back().missed);
}

// The replay at native panel pixels (docs/performance.md, "Frame loop, idle"): frames of
// 60 ms at full quality while the governor descends, then 15 ms at its floor. The lock must
// decide on the floor's frames alone: 15 ms fits 1/2 (20.2 ms at 90 Hz). Smoothed across
// the descent (cost and spread both still high 100 ms after it) it took 1/4 and, its
// 1 s headroom hold restarted by every spike, never came back.
TEST(CadenceLock, DecidesOnTheFloorsFramesNotOnTheDescentBeforeIt) {
    CadenceLock lock;
    const int64_t period = 11'111'111, budget = 9'111'111;
    int64_t now = 0, index = 0;
    for (; index < 20; ++index) lock.observe(index, now += 5 * period, (60 - 2 * index) * kMs, false, budget, period);
    for (int k = 0; k < 40; ++k, ++index) lock.observe(index, now += 2 * period, 15 * kMs, true, budget, period);
    ASSERT_EQ(lock.changes().size(), 2u);
    EXPECT_EQ(lock.changes()[1].divisor, 2) << lock.changes()[1].reason;
    EXPECT_EQ(lock.changes()[1].frame, 20 + 5) << "100 ms of the floor's frames, 22 ms apart";
}

TEST(CadenceLock, UnlocksOnlyAfterASustainedSecondOfHeadroom) {
    // 14 ms (locked to 1/2), then 7.5 ms: 82% of the 9.1 ms budget, inside the hysteresis
    // band (above the 78% unlock line, below the 92% lock line), then 5 ms.
    const int64_t drop_to_band = 100, drop_to_fast = 500;
    LoopRig rig(90.0, [&](int64_t i, double) {
        return ScriptedCost{0, i < drop_to_band ? 14 * kMs : i < drop_to_fast ? 7'500'000 : 5 * kMs};
    });
    const FrameLoopResult r = rig.run(frames(800));
    ASSERT_EQ(r.cadence.size(), 3u);
    EXPECT_EQ(r.cadence[1].divisor, 2);
    EXPECT_LT(r.cadence[1].frame, drop_to_band);
    EXPECT_EQ(r.cadence[2].divisor, 1);
    EXPECT_GT(r.cadence[2].frame, drop_to_fast) << "stayed locked through the band";
    const int64_t held = r.frames[size_t(r.cadence[2].frame)].ready_ns - r.frames[size_t(drop_to_fast)].ready_ns;
    EXPECT_GE(held, 1'000'000'000);
    EXPECT_LT(held, 1'300'000'000);
    // Unlocked: every refresh gets a new frame again.
    const ReplaySummary s = summarize(from(r, size_t(r.cadence[2].frame) + 2), rig.period());
    EXPECT_EQ(s.refreshes_without_new_frame, 0);
}

TEST(CadenceLock, AOneOffSpikeDoesNotLock) {
    LoopRig rig(90.0, [](int64_t i, double) { return ScriptedCost{0, i == 50 ? 30 * kMs : 5 * kMs}; });
    const FrameLoopResult r = rig.run(frames(200));
    EXPECT_EQ(r.cadence.size(), 1u);
}

TEST(CadenceLock, LocksToAThirdWhenHalfIsNotEnough) {
    LoopRig rig(90.0, constant_cost(0, 21 * kMs));  // over the 20.2 ms 1/2 budget, in the 31.3 ms 1/3 one
    const FrameLoopResult r = rig.run(frames(200));
    ASSERT_EQ(r.cadence.size(), 2u);
    EXPECT_EQ(r.cadence[1].divisor, 3);
    const size_t locked = first_locked(r);
    for (size_t i = locked + 1; i < r.frames.size(); ++i) {
        EXPECT_EQ(r.frames[i].vsync_ns - r.frames[i - 1].vsync_ns, 3 * rig.period());
        EXPECT_EQ(r.frames[i].predicted_display_ns, r.frames[i].vsync_ns + 2 * kMs + 3 * rig.period() / 2);
    }
}

TEST(CadenceLock, DoesNotLockWhenNoDivisorUpToTheLimitHoldsTheFrame) {
    LoopRig rig(90.0, constant_cost(0, 60 * kMs));  // over the 1/4 budget (42.4 ms)
    const FrameLoopResult r = rig.run(frames(100));
    EXPECT_EQ(r.cadence.size(), 1u) << r.cadence.back().reason;
}

TEST(CadenceLock, BudgetGrowsByOnePeriodPerDivisorStep) {
    EXPECT_EQ(CadenceLock::budget_ns(1, 9 * kMs, 11 * kMs), 9 * kMs);
    EXPECT_EQ(CadenceLock::budget_ns(3, 9 * kMs, 11 * kMs), 31 * kMs);
    EXPECT_THROW(CadenceLock(CadenceLockConfig{.max_divisor = 0}), std::invalid_argument);
}

TEST(CadenceSummary, CountsRefreshesWithoutANewFrameAndThoseNoLockExplains) {
    const int64_t p = 11'111'111;
    std::vector<FrameRecord> frames(5);
    const int64_t vsync[] = {0, 1, 3, 5, 6};
    const int divisor[] = {1, 1, 2, 1, 1};
    for (size_t i = 0; i < frames.size(); ++i) {
        frames[i].index = int64_t(i);
        frames[i].vsync_ns = 1'000'000'000 + vsync[i] * p;
        frames[i].divisor = divisor[i];
    }
    const ReplaySummary s = summarize(frames, p);
    EXPECT_EQ(s.refreshes, 7);                     // refreshes 0..6
    EXPECT_EQ(s.refreshes_without_new_frame, 2);   // refreshes 2 and 4
    EXPECT_NEAR(s.refreshes_without_new_frame_pct, 100.0 * 2 / 7, 1e-9);
    EXPECT_EQ(s.irregular_repeats, 1);             // refresh 2: frame 1 was meant for one
    EXPECT_EQ(s.cadence_changes, 2);               // intervals 1, 2, 2, 1
    EXPECT_EQ(s.frames_per_divisor.at(1), 4);
    EXPECT_EQ(s.frames_per_divisor.at(2), 1);
    EXPECT_EQ(summarize(frames).refreshes, 0) << "no period, no cadence figures";
}

}  // namespace
}  // namespace parallax
