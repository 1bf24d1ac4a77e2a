#include "tracking/trace_pose_source.hpp"

#include <stdexcept>

namespace parallax {

TracePoseSource::TracePoseSource(Trace trace, int64_t origin_ns, std::string name)
    : trace_(std::move(trace)), origin_ns_(origin_ns), name_(std::move(name)) {
    if (trace_.samples.empty()) throw std::invalid_argument("TracePoseSource: empty trace");
}

int64_t TracePoseSource::end_ns() const {
    return origin_ns_ + (trace_.samples.back().t_ns - trace_.samples.front().t_ns);
}

std::optional<PoseSample> TracePoseSource::latest(int64_t now_ns) {
    const int64_t t = trace_.samples.front().t_ns + (now_ns - origin_ns_);
    if (t < trace_.samples.front().t_ns) {
        state_ = PoseSourceState::Waiting;
        return std::nullopt;
    }
    state_ = t >= trace_.samples.back().t_ns ? PoseSourceState::Ended : PoseSourceState::Streaming;
    if (hint_ + 1 < trace_.samples.size() && trace_.samples[hint_].t_ns > t) hint_ = 0;  // time went back
    return PoseSample{now_ns, pose_at(trace_, t, &hint_)};
}

}  // namespace parallax
