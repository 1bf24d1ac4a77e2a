#include <gtest/gtest.h>

#include <stdexcept>

#include "runtime/frame/clock.hpp"
#include "runtime/frame/simulated_display.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::kMs;

TEST(SimulatedDisplay, PeriodAndLatencyComeFromTheProfileNumbers) {
    ManualClock clock;
    SimulatedDisplay display(simulated_display_config(90.0, 2.5), clock);
    EXPECT_EQ(display.refresh_period_ns(), 11'111'111);
    EXPECT_EQ(display.photon_latency_ns(), 2'500'000);
    EXPECT_EQ(display.latch_lead_ns(), 0);
}

TEST(SimulatedDisplay, VsyncsFollowThePhaseOnBothSidesOfIt) {
    ManualClock clock;
    SimulatedDisplay display(simulated_display_config(100.0, 0.0, 3 * kMs), clock);
    EXPECT_EQ(display.next_vsync(3 * kMs), 3 * kMs);       // on a vsync: that one
    EXPECT_EQ(display.next_vsync(3 * kMs + 1), 13 * kMs);  // just after: the next
    EXPECT_EQ(display.next_vsync(0), 3 * kMs);
    EXPECT_EQ(display.next_vsync(-8 * kMs), -7 * kMs);     // floor division for negative times
    EXPECT_EQ(display.next_vsync(1'000 * kMs + 5), 1'003 * kMs);
}

TEST(SimulatedDisplay, LatchLeadMovesTheDeadlineBeforeTheVsync) {
    ManualClock clock;
    SimulatedDisplayConfig config = simulated_display_config(100.0, 0.0);
    config.latch_lead_ns = 1 * kMs;
    SimulatedDisplay display(config, clock);
    EXPECT_EQ(display.next_vsync(9 * kMs), 10 * kMs);
    EXPECT_EQ(display.next_vsync(9 * kMs + 1), 20 * kMs);
}

TEST(SimulatedDisplay, DisplayTimeIsTheMidPointOfTheDisplayInterval) {
    ManualClock clock;
    SimulatedDisplay display(simulated_display_config(100.0, 2.0), clock);
    // Photons from vsync + 2 ms to vsync + 12 ms: mid-point vsync + 7 ms.
    EXPECT_EQ(display.display_time(50 * kMs), 57 * kMs);
}

TEST(SimulatedDisplay, OnTimeFrameIsShownAtItsTarget) {
    ManualClock clock(25 * kMs);
    SimulatedDisplay display(simulated_display_config(100.0, 2.0), clock);
    const PresentResult shown = display.present(30 * kMs);
    EXPECT_EQ(shown.vsync_ns, 30 * kMs);
    EXPECT_EQ(shown.display_ns, 37 * kMs);
    EXPECT_FALSE(shown.missed);
    EXPECT_EQ(shown.refreshes_late, 0);
}

TEST(SimulatedDisplay, LateFrameDropsToTheNextRefreshItCanMake) {
    ManualClock clock(41 * kMs);
    SimulatedDisplay display(simulated_display_config(100.0, 2.0), clock);
    const PresentResult shown = display.present(30 * kMs);
    EXPECT_EQ(shown.vsync_ns, 50 * kMs);
    EXPECT_TRUE(shown.missed);
    EXPECT_EQ(shown.refreshes_late, 2);
}

TEST(SimulatedDisplay, ARefreshShowsAtMostOneFrame) {
    ManualClock clock(25 * kMs);
    SimulatedDisplay display(simulated_display_config(100.0, 0.0), clock);
    EXPECT_EQ(display.present(30 * kMs).vsync_ns, 30 * kMs);
    const PresentResult second = display.present(30 * kMs);
    EXPECT_EQ(second.vsync_ns, 40 * kMs);
    EXPECT_TRUE(second.missed);
}

TEST(SimulatedDisplay, RejectsNonsenseRates) {
    ManualClock clock;
    EXPECT_THROW(SimulatedDisplay(simulated_display_config(0.0, 1.0), clock), std::invalid_argument);
    EXPECT_THROW(SimulatedDisplay(simulated_display_config(90.0, -1.0), clock), std::invalid_argument);
}

TEST(ManualClock, SleepJumpsForwardOnly) {
    ManualClock clock(100);
    clock.sleep_until(50);
    EXPECT_EQ(clock.now_ns(), 100);
    clock.sleep_until(400);
    EXPECT_EQ(clock.now_ns(), 400);
    clock.advance(-5);
    EXPECT_EQ(clock.now_ns(), 400);
}

TEST(SteadyClock, IsMonotonicAndReturnsAtOnceForAPastDeadline) {
    SteadyClock clock;
    const int64_t a = clock.now_ns();
    clock.sleep_until(a - 1'000'000'000);  // past: must not wait
    const int64_t b = clock.now_ns();
    EXPECT_GE(b, a);
    EXPECT_LT(b - a, 100 * kMs);
}

}  // namespace
}  // namespace parallax
