#pragma once
// Replays a trace as a pose source: the trace's first sample plays at host time origin_ns,
// poses in between are slerp/lerp-interpolated, after the end the last pose is held and the
// state is Ended.
#include "tracking/pose_source.hpp"
#include "tracking/trace.hpp"

namespace parallax {

class TracePoseSource final : public PoseSource {
public:
    TracePoseSource(Trace trace, int64_t origin_ns, std::string name = "trace");

    std::optional<PoseSample> latest(int64_t now_ns) override;
    PoseSourceState state() const override { return state_; }
    std::string describe() const override { return name_; }
    // Host time at which the trace ends.
    int64_t end_ns() const;

private:
    Trace trace_;
    int64_t origin_ns_;
    std::string name_;
    size_t hint_ = 0;
    PoseSourceState state_ = PoseSourceState::Waiting;
};

}  // namespace parallax
