#pragma once
// Head pose, OpenXR conventions: metres, right-handed, +Y up, -Z forward; the Hamilton
// unit quaternion maps head-local to world. Double precision: hour-long traces and
// nanosecond timestamps need it.
#include <cstdint>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace parallax {

struct Pose {
    glm::dvec3 position{0.0};
    glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // glm order: w, x, y, z
};

struct PoseSample {
    int64_t t_ns = 0;  // monotonic host clock, nanoseconds
    Pose pose;
};

}  // namespace parallax
