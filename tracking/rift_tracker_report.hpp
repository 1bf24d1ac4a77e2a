#pragma once
// Oculus Rift DK2 / CV1 tracker report (HID input report 0x0B, 64 bytes), byte by byte in
// docs/tracking.md. All multi-byte fields are little-endian except the packed IMU triples.
#include <array>
#include <cstdint>
#include <optional>
#include <span>

#include <glm/glm.hpp>

namespace parallax {

inline constexpr uint16_t kOculusVendorId = 0x2833;
inline constexpr uint16_t kRiftDk2ProductId = 0x0021;
inline constexpr uint16_t kRiftCv1ProductId = 0x0031;
inline constexpr uint8_t kRiftTrackerReportId = 0x0B;
inline constexpr size_t kRiftTrackerReportSize = 64;
inline constexpr size_t kRiftSamplesPerReport = 2;
inline constexpr double kRiftImuScale = 1e-4;  // raw LSB -> m/s^2 and rad/s

struct RiftImuSample {
    glm::dvec3 accel{0.0};  // m/s^2, IMU frame
    glm::dvec3 gyro{0.0};   // rad/s, IMU frame
};

struct RiftTrackerReport {
    uint16_t last_command_id = 0;
    uint8_t sample_count = 0;      // samples since the previous report, as sent (may exceed 2)
    uint16_t running_sample_count = 0;
    int16_t temperature_centi_c = 0;
    uint32_t timestamp_us = 0;     // device clock of the first sample, wraps every ~71.6 min
    size_t valid_samples = 0;      // min(sample_count, 2): how many of samples[] hold data
    std::array<RiftImuSample, kRiftSamplesPerReport> samples{};
    std::array<int16_t, 3> magnetometer{};  // raw, 1e-4 gauss
};

// Sign-extends the low 21 bits of `raw` (two's complement) without shifting into the
// sign bit (no undefined or implementation-defined behaviour).
int32_t sign_extend_21(uint32_t raw);

// Unpacks three signed 21-bit values from 8 bytes read as a big-endian 64-bit word:
// x = bits 63..43, y = bits 42..22, z = bits 21..1 (bit 0 unused).
std::array<int32_t, 3> unpack_imu_triple(std::span<const uint8_t, 8> bytes);

// nullopt when the bytes are not a tracker report (wrong id or size).
std::optional<RiftTrackerReport> decode_rift_tracker_report(std::span<const uint8_t> bytes);

// Inverse of the decoder, for tests and recorded streams.
std::array<uint8_t, kRiftTrackerReportSize> encode_rift_tracker_report(const RiftTrackerReport& report);

}  // namespace parallax
