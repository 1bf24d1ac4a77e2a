#pragma once
// Divisor lock: when even the cheapest quality cannot make every refresh, show each frame
// for exactly N refreshes (1/2, 1/3 ... of the refresh rate) instead of letting frames land
// on whichever refresh they happen to make. A steady 45 fps on a 90 Hz panel moves every
// object by the same step each frame; an irregular 60 fps (one refresh, then two) judders
// although it shows more frames. Headset runtimes do the same (Oculus' and SteamVR's
// half-rate modes). The decision uses measured frame times with hysteresis, like the budget
// governor: lock within 100 ms when the floor does not fit one refresh, unlock only when
// the faster cadence has fitted with room to spare for a second. See docs/frame-loop.md.
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/frame/exp_smoothing.hpp"

namespace parallax {

struct CadenceLockConfig {
    bool enabled = true;
    // Below 1/4 of the refresh (22 fps at 90 Hz) a lock is no help; a frame that fits no
    // divisor up to this one is not locked at all.
    int max_divisor = 4;
    // Lock once the smoothed frame time has been over the current cadence's budget for
    // lock_hold (the governor's lowering hold: a one-off spike or a step the pacer absorbs
    // does not lock), to the smallest divisor that fits: whose budget holds the smoothed
    // frame time plus jitter_k mean absolute deviations (2 MAD: about 1.6 sigma of a
    // normal spread; rarer misses are the pacer's business, as at every refresh).
    double jitter_k = 2.0;
    int64_t lock_hold_ns = 100'000'000;
    // Unlock to a faster cadence only when it fits under this share of its budget,
    // continuously for unlock_hold (the governor's raising line and hold): the band
    // between 78% and 100% is the hysteresis.
    double unlock_below = 0.78;
    int64_t unlock_hold_ns = 1'000'000'000;
    double tau_ns = 100e6;
};

struct CadenceChange {
    int64_t frame = 0;  // applies from frame + 1
    int divisor = 1;
    std::string reason;
};

class CadenceLock {
public:
    // Throws std::invalid_argument on max_divisor < 1.
    explicit CadenceLock(const CadenceLockConfig& config = {});

    // 1: every refresh may show a new frame (unlocked); N: every N-th refresh.
    int divisor() const { return divisor_; }

    // The budget of one frame at divisor N: `one_refresh_budget_ns` (period less latch
    // lead and minimum margin) plus the N - 1 further refreshes it may take.
    static int64_t budget_ns(int divisor, int64_t one_refresh_budget_ns, int64_t period_ns);

    // One finished frame: its measured start-to-complete time, and whether it ran at the
    // cheapest quality there is (the governor's floor, or fixed quality), the only case in
    // which a lock is taken. Returns true when the divisor changed (for the next frame).
    bool observe(int64_t frame_index, int64_t now_ns, int64_t frame_ns, bool at_quality_floor,
                 int64_t one_refresh_budget_ns, int64_t period_ns);

    // Before the loop: frames at the quality floor timed outside the clock (the replay's
    // calibrated start). When their mean is over one refresh's budget the lock is taken at
    // once, to the smallest divisor that holds mean + jitter_k MAD, as observe() would after
    // its hold; logged at frame 0. Returns true when the divisor changed.
    bool observe_calibration(const std::vector<int64_t>& floor_frame_ns, int64_t one_refresh_budget_ns,
                             int64_t period_ns);

    // Every change, starting with divisor 1 at frame 0.
    const std::vector<CadenceChange>& changes() const { return changes_; }
    double smoothed_frame_ns() const { return cost_.value; }
    double jitter_ns() const { return jitter_.value; }

private:
    void apply(int64_t frame_index, int divisor, std::string reason);
    // The smallest divisor above the current one whose budget holds `cost`; 0 when none
    // up to max_divisor does.
    int slower_divisor_for(double cost, int64_t one_refresh_budget_ns, int64_t period_ns) const;

    CadenceLockConfig config_;
    int divisor_ = 1;
    std::vector<CadenceChange> changes_;
    SmoothedValue cost_;
    SmoothedValue jitter_;  // mean absolute deviation from cost_
    bool at_floor_ = false;  // the last frame ran at the quality floor
    bool has_sample_time_ = false;
    int64_t last_sample_ns_ = 0;
    bool over_ = false;
    int64_t over_since_ns_ = 0;
    bool headroom_ = false;
    int64_t headroom_since_ns_ = 0;
    int headroom_divisor_ = 1;
};

}  // namespace parallax
