#include "runtime/frame/simulated_display.hpp"

#include <cmath>
#include <stdexcept>

namespace parallax {
SimulatedDisplayConfig simulated_display_config(double refresh_hz, double photon_latency_ms,
                                                int64_t vsync_phase_ns) {
    SimulatedDisplayConfig config;
    config.refresh_hz = refresh_hz;
    config.photon_latency_ns = std::llround(photon_latency_ms * 1e6);
    config.vsync_phase_ns = vsync_phase_ns;
    return config;
}

SimulatedDisplay::SimulatedDisplay(const SimulatedDisplayConfig& config, const Clock& clock)
    : config_(config), clock_(clock), period_ns_(0) {
    if (!(config.refresh_hz > 0.0) || !std::isfinite(config.refresh_hz)) {
        throw std::invalid_argument("simulated display: refresh rate must be positive");
    }
    if (config.photon_latency_ns < 0 || config.latch_lead_ns < 0) {
        throw std::invalid_argument("simulated display: latencies must not be negative");
    }
    period_ns_ = std::llround(1e9 / config.refresh_hz);
}

int64_t SimulatedDisplay::next_vsync(int64_t ready_ns) const {
    // Smallest vsync v = phase + k * period with v - latch_lead >= ready.
    const int64_t t = ready_ns + config_.latch_lead_ns - config_.vsync_phase_ns;
    const int64_t k = -floor_div(-t, period_ns_);  // ceil(t / period)
    return config_.vsync_phase_ns + k * period_ns_;
}

PresentResult SimulatedDisplay::present(int64_t target_vsync_ns) {
    int64_t vsync = next_vsync(clock_.now_ns());
    if (vsync < target_vsync_ns) vsync = target_vsync_ns;  // early frames wait for their slot
    if (has_latched_ && vsync <= last_latched_vsync_ns_) {
        vsync = last_latched_vsync_ns_ + period_ns_;  // one frame per refresh
    }
    has_latched_ = true;
    last_latched_vsync_ns_ = vsync;

    PresentResult result;
    result.vsync_ns = vsync;
    result.display_ns = display_time(vsync);
    result.missed = vsync > target_vsync_ns;
    result.refreshes_late = (vsync - target_vsync_ns) / period_ns_;
    return result;
}

}  // namespace parallax
