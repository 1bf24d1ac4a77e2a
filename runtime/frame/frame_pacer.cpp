#include "runtime/frame/frame_pacer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parallax {
namespace {

// From the mid-point of a frame's first refresh to the mid-point of the `divisor` refreshes
// a lock shows it for (0 unlocked), in whole ns of the same rounding as N * period / 2.
int64_t locked_display_offset(int divisor, int64_t period) { return divisor * period / 2 - period / 2; }

}  // namespace

FramePacer::FramePacer(DisplayClock& display, Clock& clock, const FramePacerConfig& config)
    : display_(display), clock_(clock), config_(config) {}

int64_t FramePacer::frame_time_estimate_ns() const {
    const double estimate =
        total_.primed ? total_.value : static_cast<double>(config_.initial_frame_time_ns);
    return std::max(config_.min_frame_time_ns, static_cast<int64_t>(std::llround(estimate)));
}

// A share of the refreshes one frame is shown for: one refresh unlocked, `divisor` under a
// lock. Locked, a frame owns N refreshes; a margin beyond half of one would trade no
// refresh, only pose age, and a frame that misses its slot is an irregular repeat.
double FramePacer::margin_cap_ns() const {
    const double shown_for = static_cast<double>(divisor_) * static_cast<double>(display_.refresh_period_ns());
    return std::max(config_.max_margin_fraction * shown_for, 0.0);
}

int64_t FramePacer::margin_ns() const {
    // Locked to 1/N, a frame owns N refreshes and the one thing that costs is its slot: a
    // late frame is an irregular repeat (judder), an early one only an older pose, which
    // the timewarp corrects. So it starts with the whole cap in hand, not the 3 MAD its
    // measured spread asks for: this machine's frame times have tails that 3 MAD does not
    // cover (docs/frame-loop.md, "Pacing model").
    if (divisor_ > 1 && config_.locked_margin_is_cap) return static_cast<int64_t>(std::llround(margin_cap_ns()));
    const double jitter_margin = config_.jitter_margin_k * jitter_.value;
    const double margin =
        std::max(static_cast<double>(config_.min_margin_ns), jitter_margin) + miss_extra_ns_;
    return static_cast<int64_t>(std::llround(std::min(margin, margin_cap_ns())));
}

FrameTiming FramePacer::predict(int64_t now_ns) const {
    const int64_t period = display_.refresh_period_ns();
    const int64_t latch_lead = display_.latch_lead_ns();
    const int64_t frame = frame_time_estimate_ns();
    const int64_t margin = margin_ns();

    // Earliest refresh the estimate alone can still make. Monado also demands the margin
    // here and otherwise skips a refresh; but a skipped refresh is certain to show a stale
    // frame while starting now with a thinner margin usually makes it, so the margin only
    // positions the wake-up and is given up, not the refresh, when time is short.
    int64_t vsync = display_.next_vsync(now_ns + frame);
    // Locked before any frame was shown (a lock from calibration frames): the first slot is
    // free to choose, and the later ones are counted from it, so it holds the margin too.
    if (!has_latched_ && divisor_ > 1) vsync = display_.next_vsync(now_ns + frame + margin);
    // Never two frames for one refresh, never a refresh at or before the one that showed
    // the previous frame (a late frame moved that one on): nothing stale is queued.
    if (has_latched_) {
        while (vsync <= last_latched_vsync_ns_) vsync += period;
        // Locked: only every divisor-th refresh after the last one shown. The frame is then
        // shown for exactly `divisor` refreshes, each one repeating it at the same phase.
        if (divisor_ > 1) {
            const int64_t step = divisor_ * period;
            const int64_t after = vsync - last_latched_vsync_ns_;
            vsync = last_latched_vsync_ns_ + ((after + step - 1) / step) * step;
        }
    }

    FrameTiming timing;
    timing.frame_id = next_frame_id_;
    timing.target_vsync_ns = vsync;
    timing.deadline_ns = vsync - latch_lead;
    timing.wake_ns = std::max(now_ns, timing.deadline_ns - frame - margin);
    timing.called_ns = now_ns;
    timing.woke_ns = timing.wake_ns;
    // The mid-point of the refreshes the frame is shown for: with a lock of N, N periods
    // from its vsync, so the pose error is balanced over all of them.
    timing.predicted_display_ns = display_.display_time(vsync) + locked_display_offset(divisor_, period);
    timing.divisor = divisor_;
    const int64_t multiple = std::max<int64_t>(divisor_, (frame + period - 1) / period);
    timing.predicted_display_period_ns = multiple * period;
    timing.predicted_frame_ns = frame;
    timing.margin_ns = margin;
    return timing;
}

FrameTiming FramePacer::wait_frame() {
    if (state_ != State::idle) throw std::logic_error("wait_frame: previous frame not ended");
    current_ = predict(clock_.now_ns());
    clock_.sleep_until(current_.wake_ns);
    current_.woke_ns = clock_.now_ns();
    ++next_frame_id_;
    state_ = State::waited;
    return current_;
}

void FramePacer::set_divisor(int divisor) {
    if (divisor < 1) throw std::invalid_argument("set_divisor: divisor must be at least 1");
    divisor_ = divisor;
}

void FramePacer::begin_frame() {
    if (state_ != State::waited) throw std::logic_error("begin_frame: wait_frame not called");
    begin_ns_ = clock_.now_ns();
    state_ = State::begun;
}

FrameOutcome FramePacer::end_frame(const FrameCosts& costs) {
    if (state_ != State::begun) throw std::logic_error("end_frame: begin_frame not called");
    FrameOutcome outcome;
    outcome.timing = current_;
    outcome.begin_ns = begin_ns_;
    outcome.ready_ns = clock_.now_ns();
    outcome.present = display_.present(current_.target_vsync_ns);
    outcome.missed = outcome.present.missed;
    outcome.display_ns =
        outcome.present.display_ns + locked_display_offset(current_.divisor, display_.refresh_period_ns());
    // When the pacer slept, the frame started at the planned wake-up: oversleeping is part
    // of what the schedule has to cover. When it did not sleep, it started on return.
    const bool slept = current_.called_ns < current_.wake_ns;
    const int64_t start = slept ? current_.wake_ns : current_.woke_ns;
    outcome.frame_ns = outcome.ready_ns - start;

    learn(outcome, costs);
    state_ = State::idle;
    return outcome;
}

void FramePacer::learn(const FrameOutcome& outcome, const FrameCosts& costs) {
    const int64_t dt = has_learned_ ? outcome.ready_ns - last_learn_ns_ : 0;
    has_learned_ = true;
    last_learn_ns_ = outcome.ready_ns;

    const double sample = static_cast<double>(outcome.frame_ns);
    // Deviation against the estimate the frame was scheduled with, before this sample.
    const double deviation = total_.primed ? std::abs(sample - total_.value) : 0.0;
    jitter_.update(deviation, dt, config_.jitter_tau_ns);
    total_.update(sample, dt, config_.rise_tau_ns, config_.fall_tau_ns);
    cpu_.update(static_cast<double>(costs.cpu_ns), dt, config_.rise_tau_ns, config_.fall_tau_ns);
    gpu_.update(static_cast<double>(costs.gpu_ns), dt, config_.rise_tau_ns, config_.fall_tau_ns);

    miss_extra_ns_ *= retained_weight(dt, config_.miss_decay_tau_ns);
    if (outcome.missed) {
        const double lateness = static_cast<double>(
            std::max<int64_t>(0, outcome.ready_ns - outcome.timing.deadline_ns));
        miss_extra_ns_ += lateness + static_cast<double>(config_.miss_step_ns);
        // Bounded like the margin itself, so a burst of misses does not take minutes to
        // decay once the cause is gone.
        miss_extra_ns_ = std::min(miss_extra_ns_, margin_cap_ns());
    }

    has_latched_ = true;
    last_latched_vsync_ns_ = outcome.present.vsync_ns;
}

}  // namespace parallax
