// parse_trace (the CSV trace format) on arbitrary text. An accepted trace must keep what the
// reader promises: strictly increasing t_ns, unit quaternions.
#include <cmath>
#include <cstdlib>
#include <string>

#include "base/input_error.hpp"
#include "tracking/trace_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const parallax::Trace trace = parallax::parse_trace(text, "fuzz.csv");
        for (size_t i = 0; i < trace.samples.size(); ++i) {
            const auto& s = trace.samples[i];
            if (i > 0 && s.t_ns <= trace.samples[i - 1].t_ns) std::abort();
            const double norm = std::sqrt(double(s.pose.orientation.x) * s.pose.orientation.x +
                                          double(s.pose.orientation.y) * s.pose.orientation.y +
                                          double(s.pose.orientation.z) * s.pose.orientation.z +
                                          double(s.pose.orientation.w) * s.pose.orientation.w);
            if (!(std::abs(norm - 1.0) < 1e-5)) std::abort();
        }
    } catch (const parallax::InputError&) {
    }
    return 0;
}
