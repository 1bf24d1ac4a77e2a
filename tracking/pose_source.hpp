#pragma once
// Where the renderer gets head poses: a live IMU or a replayed trace. latest() is cheap and
// thread-safe to call from the render thread; it never blocks on a device.
#include <cstdint>
#include <optional>
#include <string>

#include "tracking/pose.hpp"

namespace parallax {

enum class PoseSourceState {
    Waiting,       // no pose yet (device not found / not streaming yet)
    Streaming,     // fresh poses
    Stale,         // device lost: latest() keeps answering with the last pose
    Ended,         // a finite source (trace) ran out: latest() holds its last pose
};

const char* to_string(PoseSourceState s);

class PoseSource {
public:
    virtual ~PoseSource() = default;
    // The newest pose known at host time now_ns; nullopt before the first one.
    virtual std::optional<PoseSample> latest(int64_t now_ns) = 0;
    virtual PoseSourceState state() const = 0;
    virtual std::string describe() const = 0;
};

}  // namespace parallax
