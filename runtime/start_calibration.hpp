#pragma once
// The calibrated start of a realtime loop (docs/frame-loop.md, "Calibrated start"): before
// the clock runs, the governor's level is rendered once untimed (its targets, pipelines and
// lavapipe's shader JIT are first-use costs, not frame costs) and once timed. Calibrating,
// the governor judges the timed frame (BudgetGovernor::observe_calibration) and, while it
// lowers, the new level is measured the same way, so a slow start descends before the run
// instead of in its first second. When the floor itself misses the budget, more floor
// frames give the divisor lock a mean and a spread (CadenceLock::observe_calibration).
#include <cstdint>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_loop.hpp"

namespace parallax {

// One frame timed before a realtime loop, its first-use costs paid by an untimed one.
struct CalibrationFrame {
    int level = 0;
    double resolution_scale = 1.0;
    double frame_ms = 0.0;
};

// Frames timed at the quality floor when it misses the budget (the first of them the
// descent's own): the divisor lock's mean and spread before the loop.
inline constexpr int kFloorCalibrationFrames = 5;

struct StartCalibrationOptions {
    bool calibrate = true;  // false: time the start level only (the pacer's first estimate)
    bool divisor_lock = true;  // time floor frames for the lock when the floor misses
};

// Renders at `pose` as the loop renders (the scene, then the composite on its own submit)
// and leaves the renderer at the governor's final level. Returns the timed frames in order.
std::vector<CalibrationFrame> calibrate_start(StereoRenderer& renderer, const Pose& pose, BudgetGovernor& governor,
                                              Clock& clock, int64_t budget_ns, const StartCalibrationOptions& options);

// What the loop takes from them: the pacer's first estimate (the last frame) and the floor
// frames for the lock (the last kFloorCalibrationFrames when they are all at one level,
// which only the floor's extra frames are; none else).
void seed_loop(const std::vector<CalibrationFrame>& frames, FrameLoopConfig& config);

}  // namespace parallax
