#pragma once
// The display clock of `parallax view`: a window's FIFO swapchain. It keeps its own vsync
// timeline (refresh period from the monitor's video mode, phase from the first present)
// and hands each frame to the swapchain at its vsync:
//   - present() sleeps until the frame's vsync (less the latch lead) on the injected Clock,
//     then calls the present function (vkQueuePresentKHR);
//   - when the present returns promptly (Xvfb, or a compositor that does not block), the
//     clock's own timeline is the display: it paces the loop itself, one frame per vsync;
//   - when the present blocks past the vsync it was sent for by at least half a period
//     (a real display whose vsync grid disagrees with ours, FIFO holding the frame), three
//     times in a row at the same phase (within period/64: a
//     real vsync grid is exact, contention on a loaded machine is not), the measured
//     return time is taken as the vsync that latched it: the phase is re-locked to it and
//     the frame counts as shown there (late, if that is after its target). Slow calls on a
//     loaded machine (preemption) do not repeat at one phase and do not move it.
//   - a frame handed over after its vsync (the sleep overran) is shown at the next one.
// Copy costs shorter than half a period (a software present copies ~2-5 ns per pixel) do
// not move the phase, so the timeline does not drift by them.
#include <cstdint>
#include <functional>

#include "runtime/frame/clock.hpp"
#include "runtime/frame/display_clock.hpp"

namespace parallax {

struct PresentDisplayConfig {
    int64_t refresh_period_ns = 16'666'667;
    int64_t photon_latency_ns = 0;
    // The frame must be complete this long before its vsync: time for the present call.
    int64_t latch_lead_ns = 1'000'000;
};

// The refresh period: the monitor's refresh rate when it reports one (> 0 Hz), else the
// fallback (the headset's). Throws std::invalid_argument when neither is positive.
int64_t refresh_period_from_hz(int monitor_hz, double fallback_hz);

class PresentDisplayClock final : public DisplayClock {
public:
    using PresentFn = std::function<void()>;
    // `present` hands the pending image to the swapchain; clock and function must outlive
    // this object. Throws std::invalid_argument on a non-positive period or negative times.
    PresentDisplayClock(const PresentDisplayConfig& config, Clock& clock, PresentFn present);

    int64_t refresh_period_ns() const override { return config_.refresh_period_ns; }
    int64_t photon_latency_ns() const override { return config_.photon_latency_ns; }
    int64_t latch_lead_ns() const override { return config_.latch_lead_ns; }
    int64_t next_vsync(int64_t ready_ns) const override;
    PresentResult present(int64_t target_vsync_ns) override;

    // How long the last present call took, and how often the phase was re-locked to a
    // blocking present (0 when the clock paced itself throughout).
    int64_t last_present_call_ns() const { return last_call_ns_; }
    int64_t phase_relocks() const { return relocks_; }
    int64_t vsync_phase_ns() const { return phase_ns_; }

private:
    PresentDisplayConfig config_;
    Clock& clock_;
    PresentFn present_;
    int64_t phase_ns_;  // one vsync of the timeline
    bool has_latched_ = false;
    int64_t last_latched_vsync_ns_ = 0;
    int64_t last_call_ns_ = 0;
    int64_t relocks_ = 0;
    int sightings_ = 0;  // blocking presents in a row at candidate_phase_ns_, unconfirmed
    int64_t candidate_phase_ns_ = 0;
};

}  // namespace parallax
