#pragma once
// When frames reach the panel. The frame loop only asks "which refresh can a frame that is
// ready at t still make, and when will its photons be seen", and hands finished frames over.
// Implementations: SimulatedDisplay (headless runs, tests) and, with `parallax view`, a
// GLFW/FIFO swapchain clock that learns its vsync timeline from observed present times.
#include <cstdint>

namespace parallax {

// Floor division that stays correct for times before a clock's phase (a fake clock starts
// at 0; a vsync grid's phase may lie after a time asked about): vsync index arithmetic.
inline int64_t floor_div(int64_t a, int64_t b) {
    int64_t q = a / b;
    if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
    return q;
}

struct PresentResult {
    int64_t vsync_ns = 0;    // the refresh that latched the frame
    int64_t display_ns = 0;  // its display time (mid-point of the display interval)
    bool missed = false;     // latched later than the refresh the frame targeted
    int64_t refreshes_late = 0;
};

class DisplayClock {
public:
    virtual ~DisplayClock() = default;

    virtual int64_t refresh_period_ns() const = 0;
    // Vsync (latch) to first photons: scan-out and panel response.
    virtual int64_t photon_latency_ns() const = 0;
    // How long before its vsync a frame must be complete to be latched (a compositor's
    // own work, scan-out setup). The simulated panel latches at the vsync itself.
    virtual int64_t latch_lead_ns() const = 0;
    // The earliest vsync a frame that is ready at `ready_ns` can still make.
    virtual int64_t next_vsync(int64_t ready_ns) const = 0;

    // Display time of a frame latched at `vsync_ns`: the mid-point of the interval its
    // photons are shown, [vsync + latency, vsync + latency + period], as OpenXR's
    // predictedDisplayTime. A real display may override with what it measured.
    virtual int64_t display_time(int64_t vsync_ns) const {
        return vsync_ns + photon_latency_ns() + refresh_period_ns() / 2;
    }

    // Hands over a frame that is complete now and was meant for `target_vsync_ns`. A frame
    // that is late goes to the next refresh it can make (never a past one), and a refresh
    // shows at most one frame: the queue is one deep, so nothing stale piles up.
    virtual PresentResult present(int64_t target_vsync_ns) = 0;
};

}  // namespace parallax
