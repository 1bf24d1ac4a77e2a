#include "tracking/rift_tracker_report.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {
namespace {

uint16_t read_u16(std::span<const uint8_t> b, size_t at) {
    return static_cast<uint16_t>(b[at] | (b[at + 1] << 8));
}

uint32_t read_u32(std::span<const uint8_t> b, size_t at) {
    return static_cast<uint32_t>(b[at]) | (static_cast<uint32_t>(b[at + 1]) << 8) |
           (static_cast<uint32_t>(b[at + 2]) << 16) | (static_cast<uint32_t>(b[at + 3]) << 24);
}

void write_u16(uint8_t* b, uint16_t v) {
    b[0] = static_cast<uint8_t>(v);
    b[1] = static_cast<uint8_t>(v >> 8);
}

void write_u32(uint8_t* b, uint32_t v) {
    for (int i = 0; i < 4; ++i) b[i] = static_cast<uint8_t>(v >> (8 * i));
}

constexpr uint32_t kMask21 = (1u << 21) - 1;
constexpr int kTripleShift[3] = {43, 22, 1};

glm::dvec3 scaled(const std::array<int32_t, 3>& raw) {
    return glm::dvec3(raw[0], raw[1], raw[2]) * kRiftImuScale;
}

uint32_t to_raw21(double value) {
    const double lsb = std::clamp(std::round(value / kRiftImuScale), -1048576.0, 1048575.0);
    return static_cast<uint32_t>(static_cast<int32_t>(lsb)) & kMask21;
}

void pack_triple(uint8_t* out, const glm::dvec3& v) {
    uint64_t word = 0;
    for (int i = 0; i < 3; ++i) word |= static_cast<uint64_t>(to_raw21(v[i])) << kTripleShift[i];
    for (int i = 0; i < 8; ++i) out[i] = static_cast<uint8_t>(word >> (56 - 8 * i));
}

// Byte offsets inside the 64-byte report.
constexpr size_t kOffCommandId = 1, kOffSampleCount = 3, kOffRunningCount = 4, kOffTemperature = 6,
                 kOffTimestamp = 8, kOffSamples = 12, kSampleStride = 16, kOffMag = 44;

}  // namespace

int32_t sign_extend_21(uint32_t raw) {
    raw &= kMask21;
    // Flip the sign bit, then subtract its weight: maps 0x100000.. to negative values
    // using only well-defined int32 arithmetic.
    return static_cast<int32_t>(raw ^ 0x100000u) - 0x100000;
}

std::array<int32_t, 3> unpack_imu_triple(std::span<const uint8_t, 8> bytes) {
    uint64_t word = 0;
    for (uint8_t b : bytes) word = (word << 8) | b;
    return {sign_extend_21(static_cast<uint32_t>(word >> kTripleShift[0]) & kMask21),
            sign_extend_21(static_cast<uint32_t>(word >> kTripleShift[1]) & kMask21),
            sign_extend_21(static_cast<uint32_t>(word >> kTripleShift[2]) & kMask21)};
}

std::optional<RiftTrackerReport> decode_rift_tracker_report(std::span<const uint8_t> b) {
    if (b.size() < kRiftTrackerReportSize || b[0] != kRiftTrackerReportId) return std::nullopt;
    RiftTrackerReport r;
    r.last_command_id = read_u16(b, kOffCommandId);
    r.sample_count = b[kOffSampleCount];
    r.running_sample_count = read_u16(b, kOffRunningCount);
    r.temperature_centi_c = static_cast<int16_t>(read_u16(b, kOffTemperature));
    r.timestamp_us = read_u32(b, kOffTimestamp);
    // The count says how many samples the IMU took since the last report; only two fit,
    // the rest were lost. Slots beyond the count hold stale bytes and are never read.
    r.valid_samples = std::min<size_t>(r.sample_count, kRiftSamplesPerReport);
    for (size_t i = 0; i < r.valid_samples; ++i) {
        const size_t at = kOffSamples + i * kSampleStride;
        r.samples[i].accel = scaled(unpack_imu_triple(b.subspan(at).first<8>()));
        r.samples[i].gyro = scaled(unpack_imu_triple(b.subspan(at + 8).first<8>()));
    }
    for (size_t i = 0; i < 3; ++i) r.magnetometer[i] = static_cast<int16_t>(read_u16(b, kOffMag + 2 * i));
    return r;
}

std::array<uint8_t, kRiftTrackerReportSize> encode_rift_tracker_report(const RiftTrackerReport& r) {
    std::array<uint8_t, kRiftTrackerReportSize> b{};
    b[0] = kRiftTrackerReportId;
    write_u16(&b[kOffCommandId], r.last_command_id);
    b[kOffSampleCount] = r.sample_count;
    write_u16(&b[kOffRunningCount], r.running_sample_count);
    write_u16(&b[kOffTemperature], static_cast<uint16_t>(r.temperature_centi_c));
    write_u32(&b[kOffTimestamp], r.timestamp_us);
    for (size_t i = 0; i < std::min<size_t>(r.sample_count, kRiftSamplesPerReport); ++i) {
        pack_triple(&b[kOffSamples + i * kSampleStride], r.samples[i].accel);
        pack_triple(&b[kOffSamples + i * kSampleStride + 8], r.samples[i].gyro);
    }
    for (size_t i = 0; i < 3; ++i) write_u16(&b[kOffMag + 2 * i], static_cast<uint16_t>(r.magnetometer[i]));
    return b;
}

}  // namespace parallax
