#pragma once
// Test double for the renderer: each call advances a fake clock by a scripted cost, so
// frame-loop tests run in microseconds of real time and are exactly repeatable.
#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_loop.hpp"
#include "runtime/frame/frame_work.hpp"
#include "runtime/frame/simulated_display.hpp"

namespace parallax::test {

inline constexpr int64_t kMs = 1'000'000;

struct ScriptedCost {
    int64_t cpu_ns = 0;  // spent in cpu_work_before_pose
    int64_t gpu_ns = 0;  // spent in render, reported as GPU time
};

using CostScript = std::function<ScriptedCost(int64_t index, double resolution_scale)>;

inline CostScript constant_cost(int64_t cpu_ns, int64_t gpu_ns) {
    return [=](int64_t, double) { return ScriptedCost{cpu_ns, gpu_ns}; };
}

// GPU cost that scales with the pixel count plus a fixed part, like a real renderer.
inline CostScript pixel_cost(int64_t cpu_ns, int64_t fixed_gpu_ns, int64_t full_res_gpu_ns) {
    return [=](int64_t, double scale) {
        return ScriptedCost{cpu_ns, fixed_gpu_ns + static_cast<int64_t>(
                                                      static_cast<double>(full_res_gpu_ns) * scale * scale)};
    };
}

class ScriptedWork final : public FrameWork {
public:
    ScriptedWork(ManualClock& clock, CostScript script) : clock_(clock), script_(std::move(script)) {}

    void cpu_work_before_pose(const FrameContext& frame) override {
        calls.push_back("cpu");
        contexts.push_back(frame);
        cost_ = script_(frame.index, frame.quality.resolution_scale);
        clock_.advance(cost_.cpu_ns);
    }
    void sample_pose(int64_t now_ns) override {
        calls.push_back("sample");
        pose_times.push_back(now_ns);
    }
    void predict(int64_t display_ns) override {
        calls.push_back("predict");
        predict_times.push_back(display_ns);
    }
    double render(double resolution_scale) override {
        calls.push_back("render");
        scales.push_back(resolution_scale);
        clock_.advance(cost_.gpu_ns);
        return static_cast<double>(cost_.gpu_ns) * 1e-6;
    }
    FrameErrors present(const DisplayedFrame& frame) override {
        calls.push_back("present");
        shown.push_back(frame);
        // Errors that grow with latency, so reports have something to summarise.
        const double latency_ms = static_cast<double>(frame.display_ns - frame.pose_sample_ns) * 1e-6;
        FrameErrors errors;
        errors.prediction_error_deg = 0.05 * latency_ms;
        errors.display_error_deg = 0.01 * latency_ms;
        errors.timewarp_deg = 0.04 * latency_ms;
        errors.shown_orientation = std::array<double, 4>{1.0, 0.0, 0.0, 0.0};
        return errors;
    }

    std::vector<const char*> calls;
    std::vector<FrameContext> contexts;
    std::vector<int64_t> pose_times;
    std::vector<int64_t> predict_times;
    std::vector<double> scales;
    std::vector<DisplayedFrame> shown;

private:
    ManualClock& clock_;
    CostScript script_;
    ScriptedCost cost_;
};

// A whole headless setup: fake clock (starting far from zero, like a steady clock, and off
// the vsync grid), simulated 2 ms-latency display, scripted work.
struct LoopRig {
    static constexpr int64_t kStartNs = 1'000'000'000'000 + 300'000;

    ManualClock clock{kStartNs};
    SimulatedDisplay display;
    ScriptedWork work;

    LoopRig(double refresh_hz, CostScript script)
        : display(simulated_display_config(refresh_hz, 2.0), clock), work(clock, std::move(script)) {}

    FrameLoopResult run(int64_t frames, BudgetGovernor* governor = nullptr,
                        FrameLoopMode mode = FrameLoopMode::realtime) {
        FrameLoopConfig config;
        config.mode = mode;
        config.max_frames = frames;
        return run(config, governor);
    }
    FrameLoopResult run(const FrameLoopConfig& config, BudgetGovernor* governor = nullptr) {
        FrameLoop loop(clock, display, work, governor, config);
        return loop.run();
    }
    int64_t period() const { return display.refresh_period_ns(); }
};

// Refreshes inside the run that showed no new frame (a repeat of the previous image).
inline int64_t refreshes_without_new_frame(const FrameLoopResult& result, int64_t first = 1) {
    int64_t skipped = 0;
    for (size_t i = static_cast<size_t>(std::max<int64_t>(first, 1)); i < result.frames.size(); ++i) {
        skipped += (result.frames[i].vsync_ns - result.frames[i - 1].vsync_ns) / result.refresh_period_ns - 1;
    }
    return skipped;
}

inline int64_t count_missed(const FrameLoopResult& result, int64_t first = 0) {
    int64_t missed = 0;
    for (size_t i = static_cast<size_t>(first); i < result.frames.size(); ++i) missed += result.frames[i].missed;
    return missed;
}

}  // namespace parallax::test
