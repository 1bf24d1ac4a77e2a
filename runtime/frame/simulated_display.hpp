#pragma once
// A headset panel without a window: a perfect vsync timeline (refresh rate and phase) and a
// fixed photon latency, taken from the headset profile. Present time is read from the
// injected clock, so a fake clock gives fully scripted runs.
#include <cstdint>

#include "runtime/frame/clock.hpp"
#include "runtime/frame/display_clock.hpp"

namespace parallax {

struct SimulatedDisplayConfig {
    double refresh_hz = 90.0;
    int64_t vsync_phase_ns = 0;      // one vsync falls on this time (mod the period)
    int64_t photon_latency_ns = 2'000'000;
    int64_t latch_lead_ns = 0;
};

// From the headset profile's fields (HmdProfile::refresh_hz, photon_latency_ms), kept as
// plain numbers so the frame library does not depend on the asset side.
SimulatedDisplayConfig simulated_display_config(double refresh_hz, double photon_latency_ms,
                                                int64_t vsync_phase_ns = 0);

class SimulatedDisplay final : public DisplayClock {
public:
    // Throws std::invalid_argument on a non-positive refresh rate or negative latency.
    SimulatedDisplay(const SimulatedDisplayConfig& config, const Clock& clock);

    int64_t refresh_period_ns() const override { return period_ns_; }
    int64_t photon_latency_ns() const override { return config_.photon_latency_ns; }
    int64_t latch_lead_ns() const override { return config_.latch_lead_ns; }
    int64_t next_vsync(int64_t ready_ns) const override;
    PresentResult present(int64_t target_vsync_ns) override;

    // The last refresh that latched a frame; none before the first present.
    bool has_latched() const { return has_latched_; }
    int64_t last_latched_vsync_ns() const { return last_latched_vsync_ns_; }

private:
    SimulatedDisplayConfig config_;
    const Clock& clock_;
    int64_t period_ns_;
    bool has_latched_ = false;
    int64_t last_latched_vsync_ns_ = 0;
};

}  // namespace parallax
