#pragma once
// The small slice of hidapi the IMU layer uses, behind an interface so tests replace the
// headset with a fake that replays recorded report bytes (fake_hid_transport.hpp).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace parallax {

struct HidDeviceInfo {
    std::string path;  // what open() takes
    uint16_t vendor_id = 0;
    uint16_t product_id = 0;
    std::string product;
};

class HidDevice {
public:
    virtual ~HidDevice() = default;
    // Reads one input report into buf. Returns its length, 0 on timeout, -1 on error
    // (the device is gone: unplugged, or the handle broke).
    virtual int read_timeout(std::span<uint8_t> buf, int timeout_ms) = 0;
    // buf[0] is the report id; returns bytes transferred or -1.
    virtual int get_feature(std::span<uint8_t> buf) = 0;
    virtual int send_feature(std::span<const uint8_t> buf) = 0;
};

class HidTransport {
public:
    virtual ~HidTransport() = default;
    virtual std::vector<HidDeviceInfo> enumerate(uint16_t vendor_id, uint16_t product_id) = 0;
    // nullptr when the device cannot be opened (gone, or no permission).
    virtual std::unique_ptr<HidDevice> open(const std::string& path) = 0;
};

}  // namespace parallax
