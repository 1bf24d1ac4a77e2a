#include "runtime/start_calibration.hpp"

#include <cmath>
#include <utility>

namespace parallax {

std::vector<CalibrationFrame> calibrate_start(StereoRenderer& renderer, const Pose& pose, BudgetGovernor& governor,
                                              Clock& clock, int64_t budget_ns, const StartCalibrationOptions& options) {
    std::vector<CalibrationFrame> frames;
    auto render = [&] {
        renderer.render_scene(pose);
        renderer.composite(pose);
    };
    auto timed_frame = [&] {
        const int64_t begin_ns = clock.now_ns();
        render();
        const int64_t end_ns = clock.now_ns();
        frames.push_back({governor.level(), governor.resolution_scale(), 1e-6 * double(end_ns - begin_ns)});
        return std::pair{end_ns, end_ns - begin_ns};
    };
    for (;;) {
        renderer.set_resolution_scale(static_cast<float>(governor.resolution_scale()));
        render();
        const auto [end_ns, frame_ns] = timed_frame();
        if (!options.calibrate || !governor.observe_calibration(end_ns, frame_ns, budget_ns)) break;
    }
    const bool floor_over = options.calibrate && governor.level() == governor.level_count() - 1 &&
                            frames.back().frame_ms * 1e6 > double(budget_ns);
    if (floor_over && options.divisor_lock)
        for (int i = 1; i < kFloorCalibrationFrames; ++i) timed_frame();
    return frames;
}

void seed_loop(const std::vector<CalibrationFrame>& frames, FrameLoopConfig& config) {
    if (frames.empty()) return;
    config.pacer.initial_frame_time_ns = std::llround(frames.back().frame_ms * 1e6);
    config.floor_calibration_ns.clear();
    if (frames.size() < size_t(kFloorCalibrationFrames)) return;
    for (size_t i = frames.size() - kFloorCalibrationFrames; i < frames.size(); ++i) {
        if (frames[i].level != frames.back().level) {
            config.floor_calibration_ns.clear();
            return;
        }
        config.floor_calibration_ns.push_back(std::llround(frames[i].frame_ms * 1e6));
    }
}

}  // namespace parallax
