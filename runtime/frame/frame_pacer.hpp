#pragma once
// Frame pacing with the OpenXR frame contract: wait_frame() (xrWaitFrame) predicts the
// display time of the next frame and sleeps until the moment the app should start so the
// frame completes just before its latch deadline; begin_frame() (xrBeginFrame) marks the
// start of the frame's work; end_frame() (xrEndFrame) hands the frame to the display and
// learns from its measured costs. Modelled on Monado's u_pacing_app; the differences are
// in docs/frame-loop.md. One frame in flight at a time (the renderer waits for its GPU
// work before presenting), all times on the one monotonic clock, in nanoseconds.
#include <cstdint>

#include "runtime/frame/clock.hpp"
#include "runtime/frame/display_clock.hpp"
#include "runtime/frame/exp_smoothing.hpp"

namespace parallax {

struct FramePacerConfig {
    // Floor of the safety margin between predicted completion and the latch deadline
    // (Monado: U_PACING_APP_MIN_MARGIN_MS = 2 ms).
    int64_t min_margin_ns = 2'000'000;
    // Floor of the frame-time estimate (Monado: U_PACING_APP_MIN_TIME_MS = 1 ms).
    int64_t min_frame_time_ns = 1'000'000;
    // Estimate before any frame was measured (Monado starts at 2 ms CPU + 2 ms draw).
    int64_t initial_frame_time_ns = 4'000'000;

    // Wall-time constants. rise_tau is Monado's 0.8/0.2 per frame at 90 Hz
    // (-11.1 ms / ln 0.8 = 49.8 ms); falling samples are followed 4x more slowly so a
    // brief lull does not shorten the lead right before the cost comes back.
    double rise_tau_ns = 50e6;
    double fall_tau_ns = 200e6;
    // Jitter (mean absolute deviation of the frame time from its estimate) and how many
    // deviations the margin covers: 3 MAD is about 2.4 sigma, 99% of a normal spread.
    double jitter_tau_ns = 250e6;
    double jitter_margin_k = 3.0;

    // On a miss the extra margin grows at once by the lateness plus this step; between
    // misses it decays as exp(-dt / miss_decay_tau): fast up, slow down.
    int64_t miss_step_ns = 1'000'000;
    double miss_decay_tau_ns = 1e9;
    // The margin never exceeds this share of the time a frame is shown (one refresh period,
    // or N under a divisor lock): beyond it the pacer would trade whole refreshes for
    // safety, which is the governor's job (lower the cost).
    double max_margin_fraction = 0.5;
    // Under a 1/N lock: true, the margin is the whole cap (a tail frame keeps its slot; the
    // pose is older: docs/frame-loop.md, "Pacing model"); false, the learned margin, as
    // unlocked (fewer milliseconds of pose age, a miss now and then).
    bool locked_margin_is_cap = true;
};

// What wait_frame() returns: XrFrameState plus the schedule behind it.
struct FrameTiming {
    int64_t frame_id = 0;
    int64_t predicted_display_ns = 0;
    // Interval the app can sustain: the refresh period times ceil(frame time / period).
    int64_t predicted_display_period_ns = 0;
    int64_t target_vsync_ns = 0;
    int64_t deadline_ns = 0;         // latest completion that still makes target_vsync
    int64_t wake_ns = 0;             // when the app should start (planned)
    int64_t called_ns = 0;           // when wait_frame() was entered
    int64_t woke_ns = 0;             // when wait_frame() returned
    int64_t predicted_frame_ns = 0;  // frame-time estimate used for the schedule
    int64_t margin_ns = 0;           // safety margin used for the schedule
    // Refreshes each frame is shown for under a divisor lock (set_divisor); 1: unlocked.
    int divisor = 1;
};

// Measured by the app: CPU time of the frame's own work, GPU time from timestamp queries.
struct FrameCosts {
    int64_t cpu_ns = 0;
    int64_t gpu_ns = 0;
};

struct FrameOutcome {
    FrameTiming timing;
    PresentResult present;
    int64_t begin_ns = 0;
    int64_t ready_ns = 0;  // the frame was complete (end_frame entered)
    int64_t frame_ns = 0;  // measured start-to-complete time, what the schedule predicted
    // Mid-point of the interval the frame is shown: present.display_ns, moved by half the
    // further refreshes a divisor lock shows it for.
    int64_t display_ns = 0;
    bool missed = false;
};

class FramePacer {
public:
    FramePacer(DisplayClock& display, Clock& clock, const FramePacerConfig& config = {});

    // Predicts the next frame and sleeps until its wake time. Throws std::logic_error when
    // the previous frame has not been ended.
    FrameTiming wait_frame();
    // The schedule wait_frame() would choose at `now_ns`, without sleeping or side effects.
    FrameTiming predict(int64_t now_ns) const;
    void begin_frame();
    // Divisor lock (cadence_lock.hpp): from the next wait_frame, frames target every N-th
    // refresh counted from the last one that latched a frame, are predicted for the
    // mid-point of their N refreshes, and the app is woken for that refresh. 1 unlocks.
    // Throws std::invalid_argument below 1.
    void set_divisor(int divisor);
    int divisor() const { return divisor_; }
    // The frame is complete now: presents it and learns from it.
    FrameOutcome end_frame(const FrameCosts& costs);

    // Learned state, for reports, the governor and tests.
    int64_t frame_time_estimate_ns() const;
    int64_t margin_ns() const;
    double smoothed_cpu_ns() const { return cpu_.value; }
    double smoothed_gpu_ns() const { return gpu_.value; }
    double jitter_ns() const { return jitter_.value; }
    double miss_margin_ns() const { return miss_extra_ns_; }
    const FramePacerConfig& config() const { return config_; }
    const DisplayClock& display() const { return display_; }

private:
    enum class State { idle, waited, begun };

    double margin_cap_ns() const;
    void learn(const FrameOutcome& outcome, const FrameCosts& costs);

    DisplayClock& display_;
    Clock& clock_;
    FramePacerConfig config_;
    State state_ = State::idle;
    FrameTiming current_;
    int64_t begin_ns_ = 0;
    int64_t next_frame_id_ = 0;

    SmoothedValue total_;   // start-to-complete wall time
    SmoothedValue cpu_;
    SmoothedValue gpu_;
    SmoothedValue jitter_;
    double miss_extra_ns_ = 0.0;
    bool has_learned_ = false;
    int64_t last_learn_ns_ = 0;
    bool has_latched_ = false;
    int64_t last_latched_vsync_ns_ = 0;
    int divisor_ = 1;
};

}  // namespace parallax
