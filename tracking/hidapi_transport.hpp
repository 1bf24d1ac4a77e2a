#pragma once
// HidTransport on the real hidapi (hidraw backend on Linux).
#include "tracking/hid_transport.hpp"

namespace parallax {

class HidapiTransport final : public HidTransport {
public:
    HidapiTransport();   // hid_init; throws std::runtime_error when hidapi cannot start
    ~HidapiTransport() override;  // hid_exit
    HidapiTransport(const HidapiTransport&) = delete;
    HidapiTransport& operator=(const HidapiTransport&) = delete;

    std::vector<HidDeviceInfo> enumerate(uint16_t vendor_id, uint16_t product_id) override;
    std::unique_ptr<HidDevice> open(const std::string& path) override;
};

}  // namespace parallax
