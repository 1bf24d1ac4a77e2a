#include "tracking/trace_synth.hpp"

#include <cmath>
#include <functional>
#include <numbers>
#include <random>
#include <sstream>

#include "base/input_error.hpp"
#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kGravity = 9.80665;
const glm::dvec3 kStandingEye(0.0, 1.65, 0.0);
const glm::dvec3 kSeatedEye(0.0, 1.20, 0.0);

// Head pose from yaw (about +Y), pitch (about +X), roll (about -Z = forward), radians.
glm::dquat head_orientation(double yaw, double pitch, double roll) {
    return renormalized(glm::angleAxis(yaw, glm::dvec3(0, 1, 0)) * glm::angleAxis(pitch, glm::dvec3(1, 0, 0)) *
                        glm::angleAxis(roll, glm::dvec3(0, 0, 1)));
}

struct Sinusoid {
    double amplitude, freq_hz, phase;
    double at(double t) const { return amplitude * std::sin(2 * kPi * freq_hz * t + phase); }
};

using Motion = std::function<Pose(double t)>;

std::vector<Sinusoid> random_sinusoids(std::mt19937_64& rng, int count, double amplitude, double f_lo, double f_hi) {
    std::uniform_real_distribution<double> freq(f_lo, f_hi), phase(0.0, 2 * kPi);
    std::vector<Sinusoid> out;
    for (int i = 0; i < count; ++i) out.push_back({amplitude / count, freq(rng), phase(rng)});
    return out;
}

double sum_at(const std::vector<Sinusoid>& s, double t) {
    double v = 0.0;
    for (const auto& x : s) v += x.at(t);
    return v;
}

Motion look_around(std::mt19937_64& rng) {
    // Amplitudes chosen so peak speeds stay around 30..60 deg/s, as when exploring a scene.
    auto yaw = random_sinusoids(rng, 3, glm::radians(120.0), 0.03, 0.15);
    auto pitch = random_sinusoids(rng, 2, glm::radians(30.0), 0.05, 0.2);
    auto roll = random_sinusoids(rng, 2, glm::radians(6.0), 0.05, 0.2);
    auto sway = random_sinusoids(rng, 2, 0.04, 0.05, 0.3);
    return [=](double t) {
        return Pose{kStandingEye + glm::dvec3(sum_at(sway, t), 0.3 * sum_at(sway, t + 3.0), sum_at(sway, t + 7.0)),
                    head_orientation(sum_at(yaw, t), sum_at(pitch, t), sum_at(roll, t))};
    };
}

// Minimum-jerk blend s(u) = 10u^3 - 15u^4 + 6u^5; peak rate = 1.875 * delta / T.
double min_jerk(double u) { return u <= 0 ? 0 : u >= 1 ? 1 : u * u * u * (10 - 15 * u + 6 * u * u); }

struct Turn {
    double start, duration, from, delta;
};

Motion fast_turns(std::mt19937_64& rng, double seconds) {
    std::uniform_real_distribution<double> amplitude(glm::radians(40.0), glm::radians(150.0));
    std::uniform_real_distribution<double> peak(glm::radians(200.0), glm::radians(600.0));
    std::uniform_real_distribution<double> dwell(0.25, 0.9), coin(0.0, 1.0);
    std::vector<Turn> turns;
    double t = 0.3, yaw = 0.0;
    while (t < seconds) {
        // Turn back towards the front when far out, like a player tracking targets.
        const double sign = yaw > glm::radians(90.0) ? -1 : yaw < glm::radians(-90.0) ? 1 : (coin(rng) < 0.5 ? -1 : 1);
        const double delta = sign * amplitude(rng);
        const double duration = 1.875 * std::abs(delta) / peak(rng);
        turns.push_back({t, duration, yaw, delta});
        yaw += delta;
        t += duration + dwell(rng);
    }
    auto pitch = random_sinusoids(rng, 2, glm::radians(20.0), 0.1, 0.4);
    return [=](double time) {
        double y = 0.0;
        for (const Turn& tr : turns) {
            if (time < tr.start) break;
            y = tr.from + tr.delta * min_jerk((time - tr.start) / tr.duration);
        }
        return Pose{kStandingEye, head_orientation(y, sum_at(pitch, time), 0.0)};
    };
}

Motion walking(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> step_hz(1.7, 2.1), speed(1.1, 1.5);
    const double f = step_hz(rng), v = speed(rng);
    auto look = random_sinusoids(rng, 3, glm::radians(50.0), 0.05, 0.3);  // glancing around
    return [=](double t) {
        // Straight walk along -Z (forward); the head bobs once per step (2 cm), sways once
        // per stride (1.5 cm) and pitches/rolls slightly with the gait.
        const double bob = 0.02 * std::sin(2 * kPi * f * t);
        const double sway = 0.015 * std::sin(2 * kPi * 0.5 * f * t);
        const glm::dvec3 p = kStandingEye + glm::dvec3(sway, bob, -v * t);
        const double pitch = glm::radians(1.0) * std::sin(2 * kPi * f * t + 0.5) - glm::radians(8.0);
        const double roll = glm::radians(1.5) * std::sin(2 * kPi * 0.5 * f * t);
        return Pose{p, head_orientation(sum_at(look, t), pitch, roll)};
    };
}

Motion sitting(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> breath(0.2, 0.3), phase(0, 2 * kPi);
    const double f = breath(rng), ph = phase(rng);
    return [=](double t) {
        const double b = std::sin(2 * kPi * f * t + ph);
        return Pose{kSeatedEye + glm::dvec3(0.0, 0.002 * b, 0.003 * b),
                    head_orientation(glm::radians(5.0), glm::radians(-3.0 + 0.2 * b), 0.0)};
    };
}

Motion make_motion(const SynthOptions& o, std::mt19937_64& rng) {
    if (o.kind == "look-around") return look_around(rng);
    if (o.kind == "fast-turns") return fast_turns(rng, o.seconds);
    if (o.kind == "walking") return walking(rng);
    if (o.kind == "sitting") return sitting(rng);
    std::string known;
    for (const auto& k : synth_kinds()) known += (known.empty() ? "" : ", ") + k;
    throw InputError("--kind: unknown synthetic kind '" + o.kind + "' (known: " + known + ")");
}

// Body-frame gyro and specific force of the clean motion by central differences.
ImuReading ideal_imu(const Motion& m, double t, double h) {
    const Pose a = m(t - h), b = m(t), c = m(t + h);
    const glm::dvec3 w_world = quat_log(c.orientation * glm::conjugate(a.orientation)) / (2 * h);
    const glm::dvec3 acc_world = (c.position - 2.0 * b.position + a.position) / (h * h);
    const glm::dquat inv = glm::conjugate(b.orientation);
    return ImuReading{inv * w_world, inv * (acc_world + glm::dvec3(0, kGravity, 0))};
}

}  // namespace

const std::vector<std::string>& synth_kinds() {
    static const std::vector<std::string> kinds = {"look-around", "fast-turns", "walking", "sitting"};
    return kinds;
}

Trace synthesize_trace(const SynthOptions& o) {
    if (!(o.seconds > 0.0) || o.seconds > 48 * 3600.0) throw InputError("--seconds: must be in (0, 172800]");
    if (!(o.rate_hz > 0.0) || o.rate_hz > 10'000.0) throw InputError("--rate: must be in (0, 10000] Hz");
    std::mt19937_64 rng(o.seed);
    const Motion motion = make_motion(o, rng);
    const bool still = o.kind == "sitting";
    const double noise_deg = o.noise_deg >= 0 ? o.noise_deg : (still ? 0.02 : 0.0);
    const double noise_mm = o.noise_mm >= 0 ? o.noise_mm : (still ? 0.2 : 0.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    std::uniform_real_distribution<double> delay(0.0, o.jitter_ms * 1e6);
    Trace trace;
    std::ostringstream c;
    c << "parallax trace synth --kind " << o.kind << " --seconds " << o.seconds << " --rate " << o.rate_hz
      << " --seed " << o.seed << " --noise-deg " << noise_deg << " --noise-mm " << noise_mm << " --jitter-ms "
      << o.jitter_ms;
    trace.comments = {"Synthetic head motion generated by Parallax (docs/tracking.md).", c.str(),
                      "Units: metres, ns. Y-up, right-handed. Quaternion: Hamilton x,y,z,w, head->world."};
    const auto n = static_cast<int64_t>(std::floor(o.seconds * o.rate_hz)) + 1;
    const double period_ns = 1e9 / o.rate_hz;
    int64_t prev_stamp = -1;
    for (int64_t i = 0; i < n; ++i) {
        const double t = static_cast<double>(i) / o.rate_hz;
        Pose p = motion(t);
        const glm::dvec3 rot_noise(gauss(rng), gauss(rng), gauss(rng));
        const glm::dvec3 pos_noise(gauss(rng), gauss(rng), gauss(rng));
        p.orientation = renormalized(quat_exp(rot_noise * glm::radians(noise_deg)) * p.orientation);
        p.position += pos_noise * (noise_mm * 1e-3);
        int64_t stamp = std::llround(static_cast<double>(i) * period_ns + (o.jitter_ms > 0 ? delay(rng) : 0.0));
        if (stamp <= prev_stamp) stamp = prev_stamp + 1'000;  // strictly increasing, as a clock would be
        prev_stamp = stamp;
        if (!trace.samples.empty()) p.orientation = same_hemisphere(p.orientation, trace.samples.back().pose.orientation);
        trace.samples.push_back({stamp, p});
        if (o.with_imu) trace.imu.push_back(ideal_imu(motion, t, 1e-4));
    }
    return trace;
}

}  // namespace parallax
