#include <gtest/gtest.h>

#include <cmath>

#include "base/input_error.hpp"
#include "tracking/quaternion_math.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_synth.hpp"
#include "tracking/trace_writer.hpp"

using namespace parallax;

namespace {

double peak_angular_speed_deg(const Trace& t) {
    double peak = 0.0;
    for (size_t i = 1; i < t.samples.size(); ++i) {
        const double dt = static_cast<double>(t.samples[i].t_ns - t.samples[i - 1].t_ns) * 1e-9;
        peak = std::max(peak, glm::degrees(rotation_angle_between(t.samples[i - 1].pose.orientation,
                                                                  t.samples[i].pose.orientation)) / dt);
    }
    return peak;
}

}  // namespace

TEST(TraceSynth, EveryKindIsValidAndDeterministic) {
    for (const auto& kind : synth_kinds()) {
        SynthOptions o;
        o.kind = kind;
        o.seconds = 5;
        const Trace a = synthesize_trace(o), b = synthesize_trace(o);
        ASSERT_EQ(a.samples.size(), 601u) << kind;
        EXPECT_EQ(format_trace(a), format_trace(b)) << kind;
        EXPECT_NO_THROW(parse_trace(format_trace(a), kind)) << kind;  // reader accepts what synth writes
    }
}

TEST(TraceSynth, FastTurnsReachButDoNotExceed600DegPerSecond) {
    SynthOptions o;
    o.kind = "fast-turns";
    o.seconds = 30;
    o.rate_hz = 1000;
    const double peak = peak_angular_speed_deg(synthesize_trace(o));
    EXPECT_GT(peak, 400.0);
    EXPECT_LT(peak, 640.0);  // 600 deg/s yaw plus the slow pitch component
}

TEST(TraceSynth, JitterKeepsTimestampsStrictlyIncreasing) {
    SynthOptions o;
    o.kind = "walking";
    o.seconds = 10;
    o.jitter_ms = 12;
    const Trace t = synthesize_trace(o);
    for (size_t i = 1; i < t.samples.size(); ++i) ASSERT_GT(t.samples[i].t_ns, t.samples[i - 1].t_ns);
}

TEST(TraceSynth, UnknownKindIsInputError) {
    SynthOptions o;
    o.kind = "juggling";
    EXPECT_THROW(synthesize_trace(o), InputError);
}
