#pragma once
// Synthetic head motion (docs/tracking.md, "Synthetic traces"). Deterministic per seed.
// Kinds:
//   look-around  slow exploration: yaw/pitch/roll as sums of low-frequency sinusoids
//   fast-turns   quick yaw turns of 40..150 deg on minimum-jerk profiles peaking at up to
//                600 deg/s, separated by short fixations
//   walking      forward walk at ~1.3 m/s with vertical head bob at the step frequency,
//                lateral sway at half of it, and the matching small pitch/roll
//   sitting      seated and still: breathing sway plus tracker noise
// Optional tracker noise (orientation deg, position mm, white Gaussian) and host-clock
// jitter (each stamp delayed by U(0, jitter)) model a real transport.
#include <cstdint>
#include <string>
#include <vector>

#include "tracking/trace.hpp"

namespace parallax {

struct SynthOptions {
    std::string kind = "look-around";
    double seconds = 30.0;
    double rate_hz = 120.0;
    uint64_t seed = 1;
    double noise_deg = -1.0;   // < 0: the kind's own default (sitting has sensor noise)
    double noise_mm = -1.0;
    double jitter_ms = 0.0;
    bool with_imu = false;     // add gyro/accel columns derived from the clean motion
};

const std::vector<std::string>& synth_kinds();

// Throws InputError for an unknown kind or non-positive seconds/rate.
Trace synthesize_trace(const SynthOptions& options);

}  // namespace parallax
