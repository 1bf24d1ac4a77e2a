#include "tracking/hidapi_transport.hpp"

#include <hidapi/hidapi.h>

#include <stdexcept>

namespace parallax {
namespace {

std::string narrow(const wchar_t* w) {
    std::string s;
    for (; w && *w; ++w) s += *w < 128 ? static_cast<char>(*w) : '?';
    return s;
}

class HidapiDevice final : public HidDevice {
public:
    explicit HidapiDevice(hid_device* handle) : handle_(handle) {}
    ~HidapiDevice() override { hid_close(handle_); }
    HidapiDevice(const HidapiDevice&) = delete;
    HidapiDevice& operator=(const HidapiDevice&) = delete;

    int read_timeout(std::span<uint8_t> buf, int timeout_ms) override {
        return hid_read_timeout(handle_, buf.data(), buf.size(), timeout_ms);
    }
    int get_feature(std::span<uint8_t> buf) override {
        return hid_get_feature_report(handle_, buf.data(), buf.size());
    }
    int send_feature(std::span<const uint8_t> buf) override {
        return hid_send_feature_report(handle_, buf.data(), buf.size());
    }

private:
    hid_device* handle_;
};

}  // namespace

HidapiTransport::HidapiTransport() {
    if (hid_init() != 0) throw std::runtime_error("hidapi: hid_init failed");
}

HidapiTransport::~HidapiTransport() { hid_exit(); }

std::vector<HidDeviceInfo> HidapiTransport::enumerate(uint16_t vendor_id, uint16_t product_id) {
    std::vector<HidDeviceInfo> out;
    hid_device_info* list = hid_enumerate(vendor_id, product_id);
    for (hid_device_info* d = list; d; d = d->next)
        out.push_back({d->path ? d->path : "", d->vendor_id, d->product_id, narrow(d->product_string)});
    hid_free_enumeration(list);
    return out;
}

std::unique_ptr<HidDevice> HidapiTransport::open(const std::string& path) {
    hid_device* h = hid_open_path(path.c_str());
    if (!h) return nullptr;
    return std::make_unique<HidapiDevice>(h);
}

}  // namespace parallax
