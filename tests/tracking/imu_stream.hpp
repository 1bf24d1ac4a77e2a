#pragma once
// Test helper: turns a head motion (true orientation over time) into the byte stream a
// Rift would send: one 0x0B report per 1 ms IMU sample, gyro/accel consistent with it.
#include <cstdint>
#include <functional>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "tracking/quaternion_math.hpp"
#include "tracking/rift_tracker_report.hpp"

namespace parallax::test {

struct ImuStreamBuilder {
    uint32_t timestamp_us = 0xFFFF0000u;  // starts just before the u32 wrap on purpose
    glm::dquat truth{1.0, 0.0, 0.0, 0.0};
    std::vector<std::vector<uint8_t>> reports;

    // Holds body-frame rate `gyro` (rad/s) for `seconds`; accel is gravity seen in the body frame.
    void rotate(const glm::dvec3& gyro, double seconds) {
        const int n = static_cast<int>(seconds * 1000.0 + 0.5);
        for (int i = 0; i < n; ++i) {
            truth = renormalized(truth * quat_exp(gyro * 1e-3));
            RiftTrackerReport r;
            r.sample_count = 1;
            r.timestamp_us = timestamp_us;
            timestamp_us += 1000;  // wraps: unsigned arithmetic
            r.samples[0].gyro = gyro;
            r.samples[0].accel = glm::conjugate(truth) * glm::dvec3(0.0, 9.80665, 0.0);
            const auto bytes = encode_rift_tracker_report(r);
            reports.emplace_back(bytes.begin(), bytes.end());
        }
    }
    void still(double seconds) { rotate(glm::dvec3(0.0), seconds); }
};

}  // namespace parallax::test
