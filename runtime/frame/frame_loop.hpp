#pragma once
// The frame loop: display clock + pacer + governor around a FrameWork.
//  realtime  paces against the display and the clock: sleeps until the wake-up, measures,
//            misses when late, lets the governor adapt quality.
//  offline   no waiting and no misses: frame k targets refresh k of a fixed timeline and
//            samples the pose a fixed time before its display time, so two runs see
//            identical poses and quality and render identical images, as fast as the
//            machine allows. Costs are still measured, for the record.
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/cadence_lock.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/display_clock.hpp"
#include "runtime/frame/frame_pacer.hpp"
#include "runtime/frame/frame_record.hpp"
#include "runtime/frame/frame_work.hpp"

namespace parallax {

enum class FrameLoopMode { realtime, offline };

struct FrameLoopConfig {
    FrameLoopMode mode = FrameLoopMode::realtime;
    // Stop after this many frames, or before the first frame whose predicted display time
    // is duration_ns or more after the start; 0 means no limit (one of them, or
    // should_stop, must be set).
    int64_t max_frames = 0;
    int64_t duration_ns = 0;
    // Asked before every frame; true ends the loop (a window that was closed).
    std::function<bool()> should_stop;
    FramePacerConfig pacer;
    // Realtime: lock to a divisor of the refresh when the quality floor cannot make every
    // refresh (cadence_lock.hpp); `cadence.enabled = false` keeps the irregular rate.
    CadenceLockConfig cadence;
    // Realtime: frames at the quality floor timed before the loop (the replay's calibrated
    // start); the lock judges them before frame 0 (CadenceLock::observe_calibration).
    std::vector<int64_t> floor_calibration_ns;
    // Offline: pose sample to display time. Negative: one refresh period plus the latch
    // lead plus the vsync-to-display offset, the latency of a frame whose work took one
    // full period.
    int64_t offline_pose_lead_ns = -1;
    // Called after every frame (progress display, a FrameSpool).
    std::function<void(const FrameRecord&)> on_frame;
    // False: the records go to on_frame only, not into FrameLoopResult::frames, so a long
    // run's memory stays flat (the soak's criterion; replay spools them, frame_spool.hpp).
    bool keep_frames = true;
};

struct FrameLoopResult {
    std::vector<FrameRecord> frames;  // empty unless FrameLoopConfig::keep_frames
    int64_t frame_count = 0;
    std::vector<GovernorChange> governor;
    std::vector<CadenceChange> cadence;  // realtime only
    int64_t start_ns = 0;
    int64_t end_ns = 0;
    int64_t refresh_period_ns = 0;
};

// The governor's budget: the refresh period less the latch lead and the pacer's minimum
// margin, the most a frame may take and still make every refresh.
int64_t frame_budget_ns(const DisplayClock& display, const FramePacerConfig& pacer);

class FrameLoop {
public:
    // `governor` may be null: fixed full quality. In offline mode the governor's current
    // level is used as is and never changed (changes would depend on measured time).
    // Throws std::invalid_argument when neither max_frames nor duration_ns is set.
    FrameLoop(Clock& clock, DisplayClock& display, FrameWork& work, BudgetGovernor* governor,
              const FrameLoopConfig& config);

    FrameLoopResult run();

    // The governor's budget for this loop's display and pacer (the free function).
    int64_t frame_budget_ns() const;

private:
    FrameLoopResult run_realtime();
    FrameLoopResult run_offline();
    bool done(int64_t frames, int64_t predicted_display_ns, int64_t start_ns) const;
    QualitySetting quality() const;
    void keep(const FrameRecord& record, FrameLoopResult& result) const;

    Clock& clock_;
    DisplayClock& display_;
    FrameWork& work_;
    BudgetGovernor* governor_;
    FrameLoopConfig config_;
};

}  // namespace parallax
