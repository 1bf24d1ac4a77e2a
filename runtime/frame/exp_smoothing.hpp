#pragma once
// Exponential smoothing in wall time rather than per frame: a sample taken dt after the
// previous one moves the estimate by (1 - exp(-dt / tau)). At any refresh rate the estimate
// then responds over the same number of milliseconds, where a per-frame constant (Monado's
// 0.8/0.2) responds over the same number of frames: twice as fast in wall time at 120 Hz as
// at 60 Hz. A sample after a longer gap (a missed refresh) rightly counts for more.
#include <cmath>
#include <cstdint>

namespace parallax {

// Weight the old estimate keeps after `dt_ns` with time constant `tau_ns`.
inline double retained_weight(int64_t dt_ns, double tau_ns) {
    if (dt_ns <= 0) return 1.0;
    if (!(tau_ns > 0.0)) return 0.0;
    return std::exp(-static_cast<double>(dt_ns) / tau_ns);
}

// The per-frame smoothing factor that matches a time constant at one rate and back:
// alpha = exp(-period / tau)  <=>  tau = -period / ln(alpha).
inline double tau_for_per_frame_alpha(double alpha, double period_ns) {
    return -period_ns / std::log(alpha);
}

// One smoothed quantity. The first sample primes it (no bias towards an arbitrary start).
struct SmoothedValue {
    double value = 0.0;
    bool primed = false;

    // Separate time constants for rising and falling samples: a cost estimate should
    // follow a step up quickly and come down slowly.
    void update(double sample, int64_t dt_ns, double rise_tau_ns, double fall_tau_ns) {
        if (!primed) {
            value = sample;
            primed = true;
            return;
        }
        const double keep = retained_weight(dt_ns, sample > value ? rise_tau_ns : fall_tau_ns);
        value = keep * value + (1.0 - keep) * sample;
    }
    void update(double sample, int64_t dt_ns, double tau_ns) {
        update(sample, dt_ns, tau_ns, tau_ns);
    }
};

}  // namespace parallax
