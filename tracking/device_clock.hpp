#pragma once
// Device time to host time. The headset stamps samples with a free-running u32
// microsecond counter (wraps every 2^32 us ~ 71.6 min); the host sees each report some
// transport delay after it was sampled. DeviceClock unwraps the counter to 64-bit ns and
// maps it to the host monotonic clock with an offset that tracks drift:
//
//   observed  o_k = host_receive_ns - device_ns   (true offset + delay_k, delay_k >= 0)
//   estimate  e_k = min(e_{k-1} + max_drift * (device_k - device_{k-1}), o_k)
//
// The minimum filter finds the least-delayed report (delays are never negative, so the
// smallest observed offset is the best bound); the slack term lets the estimate follow a
// device clock that runs slower than the host by up to max_drift (200 ppm covers two
// +-100 ppm crystals), while a faster-running one pulls the minimum down directly.
#include <cstdint>
#include <optional>

namespace parallax {

class DeviceClock {
public:
    explicit DeviceClock(double max_drift = 200e-6) : max_drift_(max_drift) {}

    // Extends a u32 microsecond stamp to monotonic 64-bit nanoseconds (unsigned
    // difference: a wrap from 0xFFFFFFFF to 0 is a step of 1 us, not -71 minutes).
    int64_t unwrap_us(uint32_t device_us);

    // Feeds one (device, host-receive) pair; returns the host time of device_ns.
    int64_t observe(int64_t device_ns, int64_t host_receive_ns);
    // Host time of a device time with the current offset (requires one observe()).
    int64_t to_host(int64_t device_ns) const { return device_ns + offset_ns_.value_or(0); }
    std::optional<int64_t> offset_ns() const { return offset_ns_; }

    // Forget everything: a reopened device restarts its counter.
    void reset();

private:
    double max_drift_;
    std::optional<uint32_t> last_us_;
    int64_t unwrapped_us_ = 0;
    std::optional<int64_t> offset_ns_;
    int64_t last_device_ns_ = 0;
};

}  // namespace parallax
