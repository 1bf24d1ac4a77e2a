#include <gtest/gtest.h>

#include "tracking/device_clock.hpp"

using namespace parallax;

TEST(DeviceClock, UnwrapsMicrosecondCounter) {
    DeviceClock c;
    EXPECT_EQ(c.unwrap_us(0xFFFFFFFEu), 0);
    EXPECT_EQ(c.unwrap_us(0xFFFFFFFFu), 1000);
    EXPECT_EQ(c.unwrap_us(0u), 2000);        // wrapped: one microsecond later, not 71 minutes earlier
    EXPECT_EQ(c.unwrap_us(999u), 1001000);
}

TEST(DeviceClock, OffsetTracksLeastDelayAndDrift) {
    DeviceClock c(200e-6);
    const int64_t true_offset = 5'000'000'000;
    // Delays 0.1..2.1 ms, repeating; the estimate must settle at the least delay.
    for (int i = 0; i < 1000; ++i) {
        const int64_t dev = int64_t{i} * 1'000'000;
        c.observe(dev, dev + true_offset + 100'000 + (i % 7) * 300'000);
    }
    EXPECT_NEAR(static_cast<double>(*c.offset_ns() - true_offset), 100'000.0, 1'000.0);
    // Device clock now runs 100 ppm slow: the host-minus-device offset grows; estimate follows.
    int64_t offset = true_offset;
    for (int i = 1000; i < 60'000; ++i) {
        const int64_t dev = int64_t{i} * 1'000'000;
        offset += 100;  // 100 ns per 1 ms
        c.observe(dev, dev + offset + 100'000 + (i % 7) * 300'000);
    }
    EXPECT_NEAR(static_cast<double>(*c.offset_ns() - offset), 100'000.0, 50'000.0);
}
