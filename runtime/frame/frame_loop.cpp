#include "runtime/frame/frame_loop.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parallax {
namespace {

constexpr double ns_to_ms(int64_t ns) { return static_cast<double>(ns) * 1e-6; }

// The measured part of a frame: timestamps around the work's calls.
struct WorkTimes {
    int64_t start_ns = 0;
    int64_t pose_sample_ns = 0;
    int64_t render_begin_ns = 0;
    int64_t render_end_ns = 0;
    double gpu_ms = 0.0;
    // CPU time on the loop thread: everything before submission, plus whatever of the
    // render call the GPU time does not explain (recording, submission, waiting).
    int64_t cpu_ns() const {
        const int64_t gpu_ns = std::llround(gpu_ms * 1e6);
        const int64_t render_cpu = std::max<int64_t>(0, render_end_ns - render_begin_ns - gpu_ns);
        return (render_begin_ns - start_ns) + render_cpu;
    }
};

// The work's calls in their order. `pose_time_ns` is the time the pose is sampled for:
// the clock in realtime, the fixed schedule offline.
void take_errors(const FrameErrors& errors, FrameRecord& record) {
    record.prediction_error_deg = errors.prediction_error_deg;
    record.display_error_deg = errors.display_error_deg;
    record.timewarp_deg = errors.timewarp_deg;
    record.shown_orientation = errors.shown_orientation;
    record.exposure = errors.exposure;
}

WorkTimes run_work(FrameWork& work, Clock& clock, const FrameContext& frame,
                   const int64_t* offline_pose_time_ns) {
    WorkTimes times;
    times.start_ns = clock.now_ns();
    work.cpu_work_before_pose(frame);
    times.pose_sample_ns = offline_pose_time_ns ? *offline_pose_time_ns : clock.now_ns();
    work.sample_pose(times.pose_sample_ns);
    work.predict(frame.predicted_display_ns);
    times.render_begin_ns = clock.now_ns();
    times.gpu_ms = work.render(frame.quality.resolution_scale);
    times.render_end_ns = clock.now_ns();
    return times;
}

}  // namespace

FrameLoop::FrameLoop(Clock& clock, DisplayClock& display, FrameWork& work,
                     BudgetGovernor* governor, const FrameLoopConfig& config)
    : clock_(clock), display_(display), work_(work), governor_(governor), config_(config) {
    if (config_.max_frames <= 0 && config_.duration_ns <= 0 && !config_.should_stop) {
        throw std::invalid_argument("frame loop: set max_frames, duration_ns or should_stop");
    }
}

int64_t frame_budget_ns(const DisplayClock& display, const FramePacerConfig& pacer) {
    return display.refresh_period_ns() - display.latch_lead_ns() - pacer.min_margin_ns;
}

int64_t FrameLoop::frame_budget_ns() const { return parallax::frame_budget_ns(display_, config_.pacer); }

QualitySetting FrameLoop::quality() const {
    return governor_ ? governor_->setting() : QualitySetting{};
}

bool FrameLoop::done(int64_t frames, int64_t predicted_display_ns, int64_t start_ns) const {
    if (config_.max_frames > 0 && frames >= config_.max_frames) return true;
    if (config_.should_stop && config_.should_stop()) return true;
    return config_.duration_ns > 0 && predicted_display_ns - start_ns >= config_.duration_ns;
}

void FrameLoop::keep(const FrameRecord& record, FrameLoopResult& result) const {
    ++result.frame_count;
    if (config_.keep_frames) result.frames.push_back(record);
    if (config_.on_frame) config_.on_frame(record);
}

FrameLoopResult FrameLoop::run() {
    return config_.mode == FrameLoopMode::offline ? run_offline() : run_realtime();
}

FrameLoopResult FrameLoop::run_realtime() {
    FramePacer pacer(display_, clock_, config_.pacer);
    CadenceLock cadence(config_.cadence);
    if (cadence.observe_calibration(config_.floor_calibration_ns, frame_budget_ns(), display_.refresh_period_ns()))
        pacer.set_divisor(cadence.divisor());
    FrameLoopResult result;
    result.start_ns = clock_.now_ns();
    result.refresh_period_ns = display_.refresh_period_ns();

    for (int64_t index = 0;; ++index) {
        if (done(index, pacer.predict(clock_.now_ns()).predicted_display_ns, result.start_ns)) {
            break;
        }
        const FrameTiming timing = pacer.wait_frame();
        pacer.begin_frame();

        FrameContext frame;
        frame.index = index;
        frame.run_start_ns = result.start_ns;
        frame.predicted_display_ns = timing.predicted_display_ns;
        frame.display_period_ns = timing.predicted_display_period_ns;
        frame.quality = quality();
        const WorkTimes times = run_work(work_, clock_, frame, nullptr);

        const int64_t gpu_ns = std::llround(times.gpu_ms * 1e6);
        const FrameOutcome outcome = pacer.end_frame({times.cpu_ns(), gpu_ns});

        DisplayedFrame shown{index, times.pose_sample_ns, timing.predicted_display_ns,
                             outcome.display_ns, outcome.missed};
        const FrameErrors errors = work_.present(shown);

        FrameRecord record;
        record.index = index;
        record.wake_ns = timing.woke_ns;
        record.pose_sample_ns = times.pose_sample_ns;
        record.render_begin_ns = times.render_begin_ns;
        record.ready_ns = outcome.ready_ns;
        record.predicted_display_ns = timing.predicted_display_ns;
        record.display_ns = outcome.display_ns;
        record.vsync_ns = outcome.present.vsync_ns;
        record.divisor = timing.divisor;
        record.gpu_passes = work_.gpu_passes();
        record.cpu_ms = ns_to_ms(times.cpu_ns());
        record.gpu_ms = times.gpu_ms;
        record.frame_ms = ns_to_ms(outcome.frame_ns);
        record.margin_ms = ns_to_ms(timing.margin_ns);
        record.missed = outcome.missed;
        record.quality_level = frame.quality.level;
        record.resolution_scale = frame.quality.resolution_scale;
        take_errors(errors, record);
        keep(record, result);

        // The floor: the cheapest level there is (fixed quality is its own floor). Judged
        // by the level this frame ran at, before the governor moves it.
        const bool at_floor = !governor_ || frame.quality.level >= governor_->level_count() - 1;
        if (governor_) {
            governor_->observe(index, outcome.ready_ns, outcome.frame_ns, frame_budget_ns());
        }
        if (cadence.observe(index, outcome.ready_ns, outcome.frame_ns, at_floor, frame_budget_ns(),
                            display_.refresh_period_ns())) {
            pacer.set_divisor(cadence.divisor());
        }
    }
    result.end_ns = clock_.now_ns();
    if (governor_) result.governor = governor_->changes();
    result.cadence = cadence.changes();
    return result;
}

FrameLoopResult FrameLoop::run_offline() {
    const int64_t period = display_.refresh_period_ns();
    FrameLoopResult result;
    result.refresh_period_ns = period;
    // A fixed time base: run time zero is 0 whatever the clock says, so every run samples
    // the same poses at the same times.
    result.start_ns = 0;

    const int64_t first_vsync = display_.next_vsync(0);
    const int64_t vsync_to_display = display_.display_time(first_vsync) - first_vsync;
    const int64_t pose_lead = config_.offline_pose_lead_ns >= 0
                                  ? config_.offline_pose_lead_ns
                                  : period + display_.latch_lead_ns() + vsync_to_display;
    // Frame 0's pose is sampled at or after time zero.
    const int64_t vsync_0 = display_.next_vsync(pose_lead - vsync_to_display);

    int64_t last_display_ns = 0;
    for (int64_t index = 0;; ++index) {
        const int64_t vsync = vsync_0 + index * period;
        const int64_t display_ns = display_.display_time(vsync);
        if (done(index, display_ns, result.start_ns)) break;
        const int64_t pose_ns = display_ns - pose_lead;

        FrameContext frame;
        frame.index = index;
        frame.run_start_ns = result.start_ns;
        frame.predicted_display_ns = display_ns;
        frame.display_period_ns = period;
        frame.quality = quality();
        const WorkTimes times = run_work(work_, clock_, frame, &pose_ns);

        const FrameErrors errors =
            work_.present({index, pose_ns, display_ns, display_ns, false});

        FrameRecord record;
        record.index = index;
        record.wake_ns = pose_ns;
        record.pose_sample_ns = pose_ns;
        record.render_begin_ns = pose_ns;
        record.ready_ns = vsync - display_.latch_lead_ns();
        record.predicted_display_ns = display_ns;
        record.display_ns = display_ns;
        record.vsync_ns = vsync;
        record.cpu_ms = ns_to_ms(times.cpu_ns());
        record.gpu_ms = times.gpu_ms;
        record.frame_ms = ns_to_ms(times.render_end_ns - times.start_ns);
        record.quality_level = frame.quality.level;
        record.resolution_scale = frame.quality.resolution_scale;
        take_errors(errors, record);
        // The schedule's times are virtual: the measured passes keep their offsets from the
        // real render call, moved onto the frame's scheduled render start.
        record.gpu_passes = work_.gpu_passes();
        for (GpuPassSlice& pass : record.gpu_passes) {
            pass.begin_ns += record.render_begin_ns - times.render_begin_ns;
            pass.end_ns += record.render_begin_ns - times.render_begin_ns;
        }
        keep(record, result);
        last_display_ns = display_ns;
    }
    result.end_ns = last_display_ns;
    if (governor_) result.governor = governor_->changes();
    return result;
}

}  // namespace parallax
