#include "runtime/window/present_display_clock.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <utility>

namespace parallax {
namespace {

// Consecutive blocking presents at one phase that make a display's vsync grid.
constexpr int kSightings = 3;

}  // namespace

int64_t refresh_period_from_hz(int monitor_hz, double fallback_hz) {
    const double hz = monitor_hz > 0 ? double(monitor_hz) : fallback_hz;
    if (!(hz > 0.0) || !std::isfinite(hz)) throw std::invalid_argument("display: no positive refresh rate");
    return std::llround(1e9 / hz);
}

PresentDisplayClock::PresentDisplayClock(const PresentDisplayConfig& config, Clock& clock, PresentFn present)
    : config_(config), clock_(clock), present_(std::move(present)), phase_ns_(clock.now_ns()) {
    if (config.refresh_period_ns <= 0) throw std::invalid_argument("display: refresh period must be positive");
    if (config.photon_latency_ns < 0 || config.latch_lead_ns < 0)
        throw std::invalid_argument("display: latencies must not be negative");
}

int64_t PresentDisplayClock::next_vsync(int64_t ready_ns) const {
    // Smallest vsync v = phase + k * period with v - latch_lead >= ready.
    const int64_t t = ready_ns + config_.latch_lead_ns - phase_ns_;
    const int64_t k = -floor_div(-t, config_.refresh_period_ns);
    return phase_ns_ + k * config_.refresh_period_ns;
}

PresentResult PresentDisplayClock::present(int64_t target_vsync_ns) {
    const int64_t period = config_.refresh_period_ns;
    int64_t vsync = next_vsync(clock_.now_ns());
    if (vsync < target_vsync_ns) vsync = target_vsync_ns;  // early frames wait for their slot
    if (has_latched_ && vsync <= last_latched_vsync_ns_) vsync = last_latched_vsync_ns_ + period;

    // Self-pacing: a FIFO present that does not block (Xvfb) would let frames through as
    // fast as they are made, so the frame is held back to its own vsync here.
    clock_.sleep_until(vsync - config_.latch_lead_ns);
    const int64_t call_start = clock_.now_ns();
    present_();
    const int64_t returned = clock_.now_ns();
    last_call_ns_ = returned - call_start;

    // Handed over after its vsync (the sleep overran: a loaded machine): the display
    // latched it at the next vsync of the timeline.
    if (call_start > vsync) vsync = next_vsync(call_start - config_.latch_lead_ns);
    // A present that returns half a period or more after the vsync it was sent for was
    // held by the real display to a later vsync. Once kSightings in a row agree on where
    // that grid is (slow calls on a loaded machine are preemption, not a display, and do
    // not repeat at one phase), re-lock to it.
    if (returned - vsync >= period / 2) {
        const int64_t phase = returned % period;
        const int64_t apart = std::abs(phase - candidate_phase_ns_);
        if (sightings_ > 0 && std::min(apart, period - apart) <= period / 64) {
            ++sightings_;
        } else {
            sightings_ = 1;
            candidate_phase_ns_ = phase;
        }
        if (sightings_ >= kSightings) {
            phase_ns_ = returned;
            vsync = returned;
            ++relocks_;
            sightings_ = 0;
        }
    } else {
        sightings_ = 0;
    }
    has_latched_ = true;
    last_latched_vsync_ns_ = vsync;

    PresentResult result;
    result.vsync_ns = vsync;
    result.display_ns = display_time(vsync);
    result.missed = vsync > target_vsync_ns;
    result.refreshes_late = (vsync - target_vsync_ns + period / 2) / period;
    return result;
}

}  // namespace parallax
