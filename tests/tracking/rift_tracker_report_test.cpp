#include <gtest/gtest.h>

#include "tracking/rift_keep_alive.hpp"
#include "tracking/rift_tracker_report.hpp"

using namespace parallax;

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
