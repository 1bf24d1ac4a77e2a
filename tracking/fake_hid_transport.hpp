#pragma once
// A scripted HID headset for tests: replays recorded report bytes through the same
// HidTransport interface the reader uses, and can be unplugged and plugged back mid-stream.
// Thread-safe: the test thread scripts and inspects it while the reader thread reads.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <variant>

#include "tracking/hid_transport.hpp"

namespace parallax {

class FakeHidTransport final : public HidTransport {
public:
    struct Unplug {
        int absent_enumerations = 3;  // enumerate() misses the device this many times, then it is back
    };
    using Event = std::variant<std::vector<uint8_t>, Unplug>;

    FakeHidTransport(uint16_t vendor_id, uint16_t product_id);

    // Reports already queued in the device when it is opened (stale: the reader must drop them).
    void queue_stale_reports(std::vector<std::vector<uint8_t>> reports);
    void push(Event e);
    // True once every scripted event was consumed and the reader is idling on timeouts.
    bool drained() const;
    int opens() const;
    std::vector<std::vector<uint8_t>> feature_reports_sent() const;

    std::vector<HidDeviceInfo> enumerate(uint16_t vendor_id, uint16_t product_id) override;
    std::unique_ptr<HidDevice> open(const std::string& path) override;

private:
    class Device;
    friend class Device;
    int read(std::span<uint8_t> buf, int timeout_ms, int generation);

    const uint16_t vendor_id_, product_id_;
    mutable std::mutex mutex_;
    std::condition_variable cv_;
    std::deque<Event> events_;
    std::vector<std::vector<uint8_t>> stale_;
    std::vector<std::vector<uint8_t>> features_;
    int absent_for_ = 0;    // enumerations left while unplugged
    bool plugged_ = true;
    int generation_ = 0;    // bumps on unplug: handles of the old connection stay dead
    int opens_ = 0;
    bool idle_ = false;
};

}  // namespace parallax
