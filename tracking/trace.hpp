#pragma once
// In-memory head-motion trace: what trace files hold and what synthesis, replay and the
// prediction evaluator work on.
#include <optional>
#include <string>
#include <vector>

#include "tracking/pose.hpp"

namespace parallax {

// Raw IMU columns of a trace: gyro in rad/s (head frame), accelerometer in m/s^2.
struct ImuReading {
    glm::dvec3 gyro{0.0};
    glm::dvec3 accel{0.0};
};

struct Trace {
    std::vector<PoseSample> samples;  // strictly increasing t_ns, unit quaternions
    std::vector<ImuReading> imu;      // empty, or one per sample
    std::vector<std::string> comments;  // '#' lines without the '#', written back on save

    bool has_imu() const { return !imu.empty(); }
};

// The trace's pose at t_ns: slerp/lerp between the neighbouring samples, clamped to the
// first/last sample outside the trace. `hint` (optional) is an index to start searching
// from, for sequential queries; it is updated.
Pose pose_at(const Trace& trace, int64_t t_ns, size_t* hint = nullptr);

}  // namespace parallax
