#include "tracking/trace.hpp"

#include <algorithm>

#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

// Index i with samples[i].t_ns <= t < samples[i+1].t_ns; assumes t inside the trace.
size_t segment_index(const std::vector<PoseSample>& s, int64_t t_ns, size_t* hint) {
    size_t i = hint ? std::min(*hint, s.size() - 2) : 0;
    if (!hint || s[i].t_ns > t_ns) {
        const auto it = std::upper_bound(s.begin(), s.end(), t_ns,
                                         [](int64_t t, const PoseSample& p) { return t < p.t_ns; });
        i = static_cast<size_t>(it - s.begin()) - 1;
    }
    while (i + 2 < s.size() && s[i + 1].t_ns <= t_ns) ++i;  // short forward walk
    if (hint) *hint = i;
    return i;
}

}  // namespace

Pose pose_at(const Trace& trace, int64_t t_ns, size_t* hint) {
    const auto& s = trace.samples;
    if (s.empty()) return Pose{};
    if (t_ns <= s.front().t_ns) return s.front().pose;
    if (t_ns >= s.back().t_ns) return s.back().pose;
    const size_t i = segment_index(s, t_ns, hint);
    const PoseSample& a = s[i];
    const PoseSample& b = s[i + 1];
    // Differences in int64 first: absolute nanosecond times do not fit a double exactly.
    const double u = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
    Pose p;
    p.position = glm::mix(a.pose.position, b.pose.position, u);
    p.orientation = slerp_shortest(a.pose.orientation, b.pose.orientation, u);
    return p;
}

}  // namespace parallax
