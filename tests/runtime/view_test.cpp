// `parallax view`: the present display clock on a fake clock (self-pacing, late frames,
// re-locking to a display whose present blocks), and the command itself in a window on a
// private Xvfb server with validation on (PARALLAX_VALIDATION=1). Without Xvfb the window
// test skips and says so.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "runtime/frame/clock.hpp"
#include "runtime/window/present_display_clock.hpp"
#include "tests/cli_testing.hpp"

extern char** environ;

namespace parallax {
namespace {

namespace fs = std::filesystem;
constexpr int64_t kMs = 1'000'000;

PresentDisplayConfig config_100hz() {
    PresentDisplayConfig config;
    config.refresh_period_ns = 10 * kMs;
    config.photon_latency_ns = 2 * kMs;
    config.latch_lead_ns = 1 * kMs;
    return config;
}

TEST(PresentDisplayClock, RefreshPeriodFromTheMonitorElseTheHeadset) {
    EXPECT_EQ(refresh_period_from_hz(60, 90.0), 16'666'667);
    EXPECT_EQ(refresh_period_from_hz(0, 90.0), 11'111'111);  // Xvfb reports no rate
    EXPECT_THROW(refresh_period_from_hz(0, 0.0), std::invalid_argument);
}

TEST(PresentDisplayClock, PacesItselfWhenThePresentReturnsAtOnce) {
    ManualClock clock(5 * kMs);  // the first vsync is at construction: 5 ms
    std::vector<int64_t> calls;
    PresentDisplayClock display(config_100hz(), clock, [&] { calls.push_back(clock.now_ns()); });
    // Frames ready early are held back to their vsync, less the latch lead: one per refresh.
    for (int k = 1; k <= 4; ++k) {
        const int64_t target = 5 * kMs + k * 10 * kMs;  // what the pacer asks: after the last shown
        const PresentResult r = display.present(target);
        EXPECT_EQ(r.vsync_ns, 5 * kMs + k * 10 * kMs);
        EXPECT_EQ(r.display_ns, r.vsync_ns + 2 * kMs + 5 * kMs);  // latency + half a period
        EXPECT_FALSE(r.missed);
        EXPECT_EQ(calls.back(), r.vsync_ns - 1 * kMs);
    }
    EXPECT_EQ(display.phase_relocks(), 0);
}

TEST(PresentDisplayClock, ALateFrameGoesToTheNextVsyncAndCountsAsMissed) {
    ManualClock clock(0);
    PresentDisplayClock display(config_100hz(), clock, [] {});
    const int64_t target = display.next_vsync(0);  // 10 ms (0 is too close for the lead)
    ASSERT_EQ(target, 10 * kMs);
    clock.advance(9'500'000);  // ready after target - lead
    const PresentResult r = display.present(target);
    EXPECT_EQ(r.vsync_ns, 20 * kMs);
    EXPECT_TRUE(r.missed);
    EXPECT_EQ(r.refreshes_late, 1);
    // The next frame cannot take the refresh that is already showing the late one.
    EXPECT_EQ(display.present(20 * kMs).vsync_ns, 30 * kMs);
}

TEST(PresentDisplayClock, ACopyShorterThanHalfAPeriodDoesNotMoveThePhase) {
    ManualClock clock(0);
    PresentDisplayClock display(config_100hz(), clock, [&] { clock.advance(4 * kMs); });  // software copy
    for (int k = 1; k <= 20; ++k) EXPECT_EQ(display.present(display.next_vsync(clock.now_ns())).vsync_ns % (10 * kMs), 0);
    EXPECT_EQ(display.phase_relocks(), 0);
    EXPECT_EQ(display.last_present_call_ns(), 4 * kMs);
}

TEST(PresentDisplayClock, ReLocksToADisplayWhosePresentBlocksUntilItsOwnVsync) {
    ManualClock clock(0);
    // The real display's vsyncs fall at 7 ms + k * 10 ms; FIFO present returns at the next.
    const int64_t real_phase = 7 * kMs, period = 10 * kMs;
    auto block_to_real_vsync = [&] {
        const int64_t t = clock.now_ns() - real_phase;
        clock.sleep_until(real_phase + (t / period + 1) * period);
    };
    PresentDisplayClock display(config_100hz(), clock, block_to_real_vsync);
    // Our vsyncs (10, 20 ms, sent 1 ms before) really latch at 17, 27 ms: two sightings.
    EXPECT_EQ(display.present(display.next_vsync(0)).vsync_ns, 10 * kMs);
    EXPECT_EQ(display.present(20 * kMs).vsync_ns, 20 * kMs);
    EXPECT_EQ(display.phase_relocks(), 0);
    // The third (30 ms) returns at 37 ms, the same phase again: re-lock.
    const PresentResult third = display.present(30 * kMs);
    EXPECT_EQ(third.vsync_ns, 37 * kMs);
    EXPECT_TRUE(third.missed);
    EXPECT_EQ(display.phase_relocks(), 1);
    // From then on frames are sent 1 ms before the real vsync and land on it, on time.
    for (int k = 1; k <= 10; ++k) {
        const PresentResult r = display.present(display.next_vsync(clock.now_ns()));
        EXPECT_EQ(r.vsync_ns, 37 * kMs + k * period);
        EXPECT_FALSE(r.missed);
    }
    EXPECT_EQ(display.phase_relocks(), 1);
}

TEST(PresentDisplayClock, TwoSlowPresentsArePreemptionNotADisplay) {
    ManualClock clock(0);
    int calls = 0;
    PresentDisplayClock display(config_100hz(), clock, [&] { ++calls; clock.advance(calls == 3 || calls == 4 ? 8 * kMs : 0); });
    for (int k = 1; k <= 6; ++k) EXPECT_EQ(display.present(k * 10 * kMs).vsync_ns, k * 10 * kMs);
    EXPECT_EQ(display.phase_relocks(), 0);
}

TEST(PresentDisplayClock, AFrameHandedOverAfterItsVsyncIsShownAtTheNext) {
    ManualClock clock(0);
    PresentDisplayClock display(config_100hz(), clock, [] {});
    clock.advance(10 * kMs + 1);  // woke past the vsync it was meant for
    const PresentResult r = display.present(10 * kMs);
    EXPECT_EQ(r.vsync_ns, 20 * kMs);
    EXPECT_TRUE(r.missed);
}

// A private X server for the window test, killed (by its pid) when the test ends.
class XvfbServer {
public:
    XvfbServer() {
        std::mt19937 rng(std::random_device{}());
        for (int attempt = 0; attempt < 5 && pid_ <= 0; ++attempt) {
            const int display = 100 + int(rng() % 800);
            if (fs::exists("/tmp/.X11-unix/X" + std::to_string(display))) continue;
            start(display);
        }
    }
    ~XvfbServer() {
        if (pid_ > 0) {
            ::kill(pid_, SIGTERM);
            ::waitpid(pid_, nullptr, 0);
        }
    }
    XvfbServer(const XvfbServer&) = delete;
    XvfbServer& operator=(const XvfbServer&) = delete;

    bool running() const { return pid_ > 0; }
    std::string display() const { return ":" + std::to_string(display_); }

private:
    void start(int display) {
        const std::string name = ":" + std::to_string(display);
        std::vector<std::string> args{"Xvfb", name, "-screen", "0", "1280x1024x24", "-nolisten", "tcp"};
        std::vector<char*> argv;
        for (auto& a : args) argv.push_back(a.data());
        argv.push_back(nullptr);
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
        posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
        pid_t pid = 0;
        const int spawned = posix_spawnp(&pid, "Xvfb", &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        if (spawned != 0) return;
        // Ready when its socket appears; gone if it exited (display taken, no permission).
        const fs::path socket = "/tmp/.X11-unix/X" + std::to_string(display);
        for (int i = 0; i < 100; ++i) {
            if (fs::exists(socket)) {
                pid_ = pid;
                display_ = display;
                return;
            }
            if (::waitpid(pid, nullptr, WNOHANG) == pid) return;
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
        ::kill(pid, SIGTERM);
        ::waitpid(pid, nullptr, 0);
    }

    pid_t pid_ = -1;
    int display_ = 0;
};

TEST(ViewCli, OneSecondOfTheTraceInAWindowUnderXvfbWithValidation) {
    XvfbServer xvfb;
    if (!xvfb.running()) GTEST_SKIP() << "no X server: Xvfb (package xvfb, scripts/install-deps.sh) could not be started";
    const fs::path dir = fs::path(PARALLAX_TEST_OUTPUT_DIR) / "view_cli";
    fs::remove_all(dir);
    fs::create_directories(dir);
    const fs::path report = dir / "R.json";
    ::setenv("DISPLAY", xvfb.display().c_str(), 1);
    const testing::CliRun run =
        testing::run_parallax("view --source trace --seconds 1 --scale 0.25 --report '" + report.string() + "'", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err.find("vulkan validation"), std::string::npos) << run.err;
    EXPECT_NE(run.out.find("start calibrated: level 0 "), std::string::npos) << run.out;  // as replays start

    std::ifstream in(report);
    const nlohmann::json json = nlohmann::json::parse(in);
    EXPECT_EQ(json["mode"], "view");
    const auto& frames = json["per_frame"];
    ASSERT_GT(frames.size(), 0u);
    EXPECT_EQ(json["frames"].get<size_t>(), frames.size());
    const int64_t period = json["refresh_period_ns"].get<int64_t>();
    ASSERT_GT(period, 0);
    // Xvfb's present does not wait for a vsync, so the clock paces itself on its own grid;
    // only a re-lock (slow presents on a loaded machine can rarely mimic a display) shifts
    // the grid, once each. How often a loaded machine presents slowly three times at one
    // phase is the machine's, so re-locks are bounded as rare (one, plus one per 10 frames),
    // not counted: a re-lock needs three blocking presents, so a clock that re-locked on
    // every run of slow presents (up to one per 3 frames) would exceed it.
    const int64_t relocks = json["phase_relocks"].get<int64_t>();
    int64_t off_grid = 0;
    for (size_t i = 0; i < frames.size(); ++i) {
        const auto& f = frames[i];
        EXPECT_GT(f["display_ns"].get<int64_t>(), f["pose_sample_ns"].get<int64_t>()) << "frame " << i;
        EXPECT_GE(f["display_ns"].get<int64_t>(), f["predicted_display_ns"].get<int64_t>()) << "frame " << i;
        if (i == 0) continue;
        // One refresh shows at most one frame, and every frame is shown from a vsync on (its
        // display time is the mid-point of the refreshes it is shown for: half a period off
        // the grid under a 1/2 lock, which the calibrated start may take from frame 0).
        const int64_t gap = f["vsync_ns"].get<int64_t>() - frames[i - 1]["vsync_ns"].get<int64_t>();
        EXPECT_GT(gap, 0) << "frame " << i;
        if (gap % period != 0) ++off_grid;
        else EXPECT_GE(gap, period) << "frame " << i;
    }
    EXPECT_LE(off_grid, relocks) << off_grid << " vsync gaps are not multiples of " << period << " ns";
    EXPECT_LE(relocks, 1 + int64_t(frames.size()) / 10) << relocks << " re-locks in " << frames.size() << " frames";
}

}  // namespace
}  // namespace parallax
