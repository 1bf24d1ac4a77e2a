#include <gtest/gtest.h>

#include <initializer_list>

#include "tracking/rift_keep_alive.hpp"
#include "tracking/rift_tracker_report.hpp"

using namespace parallax;

namespace {

// What a literal report's header and magnetometer decode to.
struct LiteralHeader {
    uint16_t last_command_id;
    uint8_t sample_count;
    size_t valid_samples;
    uint16_t running_sample_count;
    int16_t temperature_centi_c;
    uint32_t timestamp_us;
    std::array<int16_t, 3> magnetometer;
};

void expect_header(const RiftTrackerReport& r, const LiteralHeader& h) {
    EXPECT_EQ(r.last_command_id, h.last_command_id);
    EXPECT_EQ(r.sample_count, h.sample_count);
    EXPECT_EQ(r.valid_samples, h.valid_samples);
    EXPECT_EQ(r.running_sample_count, h.running_sample_count);
    EXPECT_EQ(r.temperature_centi_c, h.temperature_centi_c);
    EXPECT_EQ(r.timestamp_us, h.timestamp_us);
    for (int i = 0; i < 3; ++i) EXPECT_EQ(r.magnetometer[i], h.magnetometer[i]) << "magnetometer " << i;
}

// The decoded vectors in the report's order (sample 0 accel, gyro, sample 1 accel, gyro),
// as many as `expected` has, each axis within 1e-12 of it.
void expect_vectors(const RiftTrackerReport& r, std::initializer_list<glm::dvec3> expected) {
    const glm::dvec3 decoded[4] = {r.samples[0].accel, r.samples[0].gyro, r.samples[1].accel, r.samples[1].gyro};
    int v = 0;
    for (const glm::dvec3& e : expected) {
        for (int i = 0; i < 3; ++i) EXPECT_NEAR(decoded[v][i], e[i], 1e-12) << "vector " << v << " axis " << i;
        ++v;
    }
}

}  // namespace

TEST(RiftReport, SignExtends21BitValues) {
    EXPECT_EQ(sign_extend_21(0x000000), 0);
    EXPECT_EQ(sign_extend_21(0x000001), 1);
    EXPECT_EQ(sign_extend_21(0x0FFFFF), 1048575);    // largest positive
    EXPECT_EQ(sign_extend_21(0x100000), -1048576);   // most negative
    EXPECT_EQ(sign_extend_21(0x1FFFFF), -1);
    EXPECT_EQ(sign_extend_21(0xFFFFFFFF), -1);       // bits above 21 are ignored
}

TEST(RiftReport, UnpacksHandBuiltTriple) {
    // x = -1 (0x1FFFFF), y = 0x100000 (most negative), z = 0x0FFFFF (most positive):
    // word = x<<43 | y<<22 | z<<1.
    const uint64_t word = (uint64_t{0x1FFFFF} << 43) | (uint64_t{0x100000} << 22) | (uint64_t{0x0FFFFF} << 1);
    uint8_t bytes[8];
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<uint8_t>(word >> (56 - 8 * i));
    const auto v = unpack_imu_triple(std::span<const uint8_t, 8>(bytes, 8));
    EXPECT_EQ(v[0], -1);
    EXPECT_EQ(v[1], -1048576);
    EXPECT_EQ(v[2], 1048575);
}

TEST(RiftReport, DecodesHandBuiltReport) {
    uint8_t b[64] = {};
    b[0] = 0x0B;
    b[1] = 0x34; b[2] = 0x12;         // last command id 0x1234
    b[3] = 5;                          // 5 samples taken, only 2 fit
    b[6] = 0xC4; b[7] = 0x09;         // 25.00 C
    b[8] = 0xFF; b[9] = 0xFF; b[10] = 0xFF; b[11] = 0xFF;  // timestamp 0xFFFFFFFF (about to wrap)
    // Sample 0 accel: x = 98066 (9.8066 m/s^2), y = -98066, z = 0.
    const uint64_t ax = 98066, ay = static_cast<uint32_t>(-98066) & 0x1FFFFF;
    const uint64_t word = (ax << 43) | (ay << 22);
    for (int i = 0; i < 8; ++i) b[12 + i] = static_cast<uint8_t>(word >> (56 - 8 * i));
    b[44] = 0x10; b[45] = 0x80;       // mag x = -32752
    const auto r = decode_rift_tracker_report(b);
    ASSERT_TRUE(r);
    EXPECT_EQ(r->last_command_id, 0x1234);
    EXPECT_EQ(r->sample_count, 5);
    EXPECT_EQ(r->valid_samples, 2u);
    EXPECT_EQ(r->temperature_centi_c, 2500);
    EXPECT_EQ(r->timestamp_us, 0xFFFFFFFFu);
    EXPECT_NEAR(r->samples[0].accel.x, 9.8066, 1e-12);
    EXPECT_NEAR(r->samples[0].accel.y, -9.8066, 1e-12);
    EXPECT_EQ(r->samples[0].accel.z, 0.0);
    EXPECT_EQ(r->magnetometer[0], -32752);
}

// Reports written byte by byte from the published DK2/CV1 layout (docs/tracking.md; the
// same layout OpenHMD's rift driver reads), not from the decoder's shift constants. A
// packed triple is 8 bytes b0..b7 read as one big-endian word, 21 bits per value:
//   x = b0<<13 | b1<<5 | b2>>3
//   y = (b2 & 0x07)<<18 | b3<<10 | b4<<2 | b5>>6
//   z = (b5 & 0x3F)<<15 | b6<<7 | b7>>1          (bit 0 of b7 unused)
// and a value v >= 0x100000 is negative: v - 0x200000. One LSB is 1e-4 m/s^2 or rad/s.

// A DK2 lying still and level: one new sample, gravity on the IMU's +Y.
TEST(RiftReport, DecodesALiteralDk2ReportAtRest) {
    const uint8_t b[64] = {
        0x0B,                                            // 0: report id
        0x07, 0x00,                                      // 1-2: last command id 7
        0x01,                                            // 3: one sample taken
        0x34, 0x12,                                      // 4-5: running count 0x1234 = 4660
        0x8C, 0x0A,                                      // 6-7: 0x0A8C = 2700 -> 27.00 C
        0x80, 0x96, 0x98, 0x00,                          // 8-11: 0x00989680 = 10 000 000 us
        // 12-19 sample 0 accel. x = 0, z = 0;
        // y = (0x00&7)<<18 | 0x5F<<10 | 0xCD<<2 | 0x00>>6 = 97280 + 820 = 98100 -> 9.81 m/s^2
        0x00, 0x00, 0x00, 0x5F, 0xCD, 0x00, 0x00, 0x00,
        // 20-27 sample 0 gyro. x = 0xFF<<13 | 0xFF<<5 | 0xA0>>3 = 0x1FE000 + 0x1FE0 + 0x14
        // = 0x1FFFF4 -> 0x1FFFF4 - 0x200000 = -12 -> -0.0012 rad/s;
        // y = (0xA0&7)<<18 | 0x00<<10 | 0x01<<2 | 0x40>>6 = 4 + 1 = 5 -> 0.0005 rad/s; z = 0
        0xFF, 0xFF, 0xA0, 0x00, 0x01, 0x40, 0x00, 0x00,
        // 28-43 sample 1: stale bytes (only one sample is new); must not be read
        0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA, 0xAA,
        0x90, 0x01,                                      // 44-45: mag x 0x0190 = 400
        0x50, 0xFB,                                      // 46-47: mag y 0xFB50 = -1200
        0xC4, 0x09,                                      // 48-49: mag z 0x09C4 = 2500
        // 50-63 LED frame count/timestamp/id/phase, exposure count/timestamp: not decoded
        0x2A, 0x00, 0x10, 0x27, 0x00, 0x00, 0x03, 0x01, 0x05, 0x00, 0x20, 0x4E, 0x00, 0x00};
    const auto r = decode_rift_tracker_report(b);
    ASSERT_TRUE(r);
    expect_header(*r, {7, 1, 1, 4660, 2700, 10000000, {400, -1200, 2500}});
    expect_vectors(*r, {{0.0, 9.81, 0.0}, {-0.0012, 0.0005, 0.0}});
    EXPECT_EQ(r->samples[1].accel, glm::dvec3(0.0));  // the stale slot stays unread
    EXPECT_EQ(r->samples[1].gyro, glm::dvec3(0.0));
}

// A CV1 turning, 1 ms before its clock wraps, having taken three samples (one was lost),
// with the extreme 21-bit codes in the second sample.
TEST(RiftReport, DecodesALiteralCv1ReportWithExtremeCodes) {
    const uint8_t b[64] = {
        0x0B,                                            // 0: report id
        0xEF, 0xBE,                                      // 1-2: last command id 0xBEEF
        0x03,                                            // 3: three samples taken, two fit
        0xFF, 0xFF,                                      // 4-5: running count 65535
        0x00, 0xFE,                                      // 6-7: 0xFE00 = -512 -> -5.12 C
        0x18, 0xFC, 0xFF, 0xFF,                          // 8-11: 0xFFFFFC18 = 2^32 - 1000 us
        // 12-19 sample 0 accel.
        // x = 0xFF<<13 | 0xC1<<5 | 0x80>>3 = 0x1FE000 + 0x1820 + 0x10 = 0x1FF830 -> -2000 -> -0.2
        // y = (0x80&7)<<18 | 0x5D<<10 | 0xF2<<2 | 0x00>>6 = 95232 + 968 = 96200 -> 9.62
        // z = (0x00&0x3F)<<15 | 0x94<<7 | 0x70>>1 = 18944 + 56 = 19000 -> 1.9 m/s^2
        0xFF, 0xC1, 0x80, 0x5D, 0xF2, 0x00, 0x94, 0x70,
        // 20-27 sample 0 gyro.
        // x = 0x00<<13 | 0x6D<<5 | 0x67>>3 = 3488 + 12 = 3500 -> 0.35 rad/s
        // y = (0x67&7)<<18 | 0xFF<<10 | 0x51<<2 | 0x00>>6 = 0x1C0000 + 0x3FC00 + 0x144 = 0x1FFD44
        //   -> 0x1FFD44 - 0x200000 = -700 -> -0.07 rad/s
        // z = (0x00&0x3F)<<15 | 0x00<<7 | 0x02>>1 = 1 -> 0.0001 rad/s (the smallest step)
        0x00, 0x6D, 0x67, 0xFF, 0x51, 0x00, 0x00, 0x02,
        // 28-35 sample 1 accel.
        // x = 0x7F<<13 | 0xFF<<5 | 0xFC>>3 = 0xFE000 + 0x1FE0 + 0x1F = 0x0FFFFF -> 1048575 -> 104.8575
        // y = (0xFC&7)<<18 | 0 | 0 | 0x3F>>6 = 0x100000 -> -1048576 -> -104.8576
        // z = (0x3F&0x3F)<<15 | 0xFF<<7 | 0xFE>>1 = 0x1F8000 + 0x7F80 + 0x7F = 0x1FFFFF -> -1 -> -0.0001
        0x7F, 0xFF, 0xFC, 0x00, 0x00, 0x3F, 0xFF, 0xFE,
        // 36-43 sample 1 gyro. x = y = 0; z = (0x20&0x3F)<<15 = 0x100000 -> -104.8576 rad/s
        0x00, 0x00, 0x00, 0x00, 0x00, 0x20, 0x00, 0x00,
        0x00, 0x80,                                      // 44-45: mag x 0x8000 = -32768
        0xFF, 0x7F,                                      // 46-47: mag y 0x7FFF = 32767
        0xFF, 0xFF,                                      // 48-49: mag z 0xFFFF = -1
        // 50-63: LED sync data, not decoded
        0x11, 0x22, 0x33, 0x44, 0x55, 0x66, 0x77, 0x88, 0x99, 0xAA, 0xBB, 0xCC, 0xDD, 0xEE};
    const auto r = decode_rift_tracker_report(b);
    ASSERT_TRUE(r);
    expect_header(*r, {0xBEEF, 3, 2, 65535, -512, 4294966296u, {-32768, 32767, -1}});
    expect_vectors(*r, {{-0.2, 9.62, 1.9}, {0.35, -0.07, 0.0001}, {104.8575, -104.8576, -0.0001}, {0.0, 0.0, -104.8576}});
}

// The encoder (used by the fake HID transport and recorded streams) writes the same bytes.
TEST(RiftReport, EncoderWritesTheLiteralDk2Bytes) {
    RiftTrackerReport r;
    r.last_command_id = 7;
    r.sample_count = 1;
    r.running_sample_count = 4660;
    r.temperature_centi_c = 2700;
    r.timestamp_us = 10000000;
    r.samples[0].accel = glm::dvec3(0.0, 9.81, 0.0);
    r.samples[0].gyro = glm::dvec3(-0.0012, 0.0005, 0.0);
    r.magnetometer = {400, -1200, 2500};
    const std::array<uint8_t, 28> head = {0x0B, 0x07, 0x00, 0x01, 0x34, 0x12, 0x8C, 0x0A, 0x80, 0x96,
                                          0x98, 0x00, 0x00, 0x00, 0x00, 0x5F, 0xCD, 0x00, 0x00, 0x00,
                                          0xFF, 0xFF, 0xA0, 0x00, 0x01, 0x40, 0x00, 0x00};
    const auto bytes = encode_rift_tracker_report(r);
    for (size_t i = 0; i < head.size(); ++i) EXPECT_EQ(bytes[i], head[i]) << "byte " << i;
    const std::array<uint8_t, 6> mag = {0x90, 0x01, 0x50, 0xFB, 0xC4, 0x09};
    for (size_t i = 0; i < mag.size(); ++i) EXPECT_EQ(bytes[44 + i], mag[i]) << "byte " << 44 + i;
}

TEST(RiftReport, ExtremeCodesRoundTrip) {
    RiftTrackerReport in;
    in.sample_count = 2;
    in.timestamp_us = 123;
    in.samples[0].accel = glm::dvec3(104.8575, -104.8576, 0.0001);  // +max, -max codes, 1 LSB
    in.samples[1].gyro = glm::dvec3(-0.0001, 0.0, 104.8575);
    const auto bytes = encode_rift_tracker_report(in);
    const auto out = decode_rift_tracker_report(bytes);
    ASSERT_TRUE(out);
    for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(out->samples[0].accel[i], in.samples[0].accel[i], 1e-9);
        EXPECT_NEAR(out->samples[1].gyro[i], in.samples[1].gyro[i], 1e-9);
    }
}

TEST(RiftReport, ZeroSamplesAndForeignReportsAreHandled) {
    uint8_t b[64] = {};
    b[0] = 0x0B;
    EXPECT_EQ(decode_rift_tracker_report(b)->valid_samples, 0u);
    b[0] = 0x0C;
    EXPECT_FALSE(decode_rift_tracker_report(b));
    EXPECT_FALSE(decode_rift_tracker_report(std::span<const uint8_t>(b, 10)));
}

TEST(RiftKeepAlive, EncodesFeatureReport) {
    const auto k = encode_rift_keep_alive(0x0102, 10000);
    const std::array<uint8_t, 6> expected = {0x11, 0x02, 0x01, 0x0B, 0x10, 0x27};
    EXPECT_EQ(k, expected);
}
