#include "tracking/fake_hid_transport.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

namespace parallax {

class FakeHidTransport::Device final : public HidDevice {
public:
    Device(FakeHidTransport& owner, int generation) : owner_(owner), generation_(generation) {}
    int read_timeout(std::span<uint8_t> buf, int timeout_ms) override { return owner_.read(buf, timeout_ms, generation_); }
    int get_feature(std::span<uint8_t> buf) override { return static_cast<int>(buf.size()); }
    int send_feature(std::span<const uint8_t> buf) override {
        std::lock_guard lock(owner_.mutex_);
        if (!owner_.plugged_ || owner_.generation_ != generation_) return -1;
        owner_.features_.emplace_back(buf.begin(), buf.end());
        return static_cast<int>(buf.size());
    }

private:
    FakeHidTransport& owner_;
    const int generation_;
};

FakeHidTransport::FakeHidTransport(uint16_t vendor_id, uint16_t product_id)
    : vendor_id_(vendor_id), product_id_(product_id) {}

void FakeHidTransport::queue_stale_reports(std::vector<std::vector<uint8_t>> reports) {
    std::lock_guard lock(mutex_);
    stale_ = std::move(reports);
}

void FakeHidTransport::push(Event e) {
    {
        std::lock_guard lock(mutex_);
        events_.push_back(std::move(e));
        idle_ = false;
    }
    cv_.notify_all();
}

bool FakeHidTransport::drained() const {
    std::lock_guard lock(mutex_);
    return events_.empty() && idle_ && plugged_;
}

int FakeHidTransport::opens() const {
    std::lock_guard lock(mutex_);
    return opens_;
}

std::vector<std::vector<uint8_t>> FakeHidTransport::feature_reports_sent() const {
    std::lock_guard lock(mutex_);
    return features_;
}

std::vector<HidDeviceInfo> FakeHidTransport::enumerate(uint16_t vendor_id, uint16_t product_id) {
    std::lock_guard lock(mutex_);
    if (!plugged_ && --absent_for_ <= 0) plugged_ = true;  // the user plugged it back in
    if (!plugged_ || vendor_id != vendor_id_ || (product_id != 0 && product_id != product_id_)) return {};
    return {HidDeviceInfo{"fake:" + std::to_string(generation_), vendor_id_, product_id_, "Fake Rift"}};
}

std::unique_ptr<HidDevice> FakeHidTransport::open(const std::string&) {
    std::lock_guard lock(mutex_);
    if (!plugged_) return nullptr;
    ++opens_;
    return std::make_unique<Device>(*this, generation_);
}

int FakeHidTransport::read(std::span<uint8_t> buf, int timeout_ms, int generation) {
    std::unique_lock lock(mutex_);
    if (!plugged_ || generation != generation_) return -1;
    auto copy_out = [&](const std::vector<uint8_t>& r) {
        const size_t n = std::min(r.size(), buf.size());
        std::memcpy(buf.data(), r.data(), n);
        return static_cast<int>(n);
    };
    if (!stale_.empty()) {
        const auto r = stale_.front();
        stale_.erase(stale_.begin());
        return copy_out(r);
    }
    // A non-blocking read only sees what is already buffered (the stale reports); scripted
    // events are the future and arrive on blocking reads.
    if (timeout_ms == 0) return 0;
    if (events_.empty()) {
        idle_ = true;
        // Wait like a real device would, but wake as soon as the test scripts more.
        cv_.wait_for(lock, std::chrono::milliseconds(std::min(timeout_ms, 5)), [&] { return !events_.empty(); });
        if (events_.empty()) return 0;
    }
    Event e = std::move(events_.front());
    events_.pop_front();
    if (auto* unplug = std::get_if<Unplug>(&e)) {
        plugged_ = false;
        absent_for_ = unplug->absent_enumerations;
        ++generation_;
        return -1;
    }
    return copy_out(std::get<std::vector<uint8_t>>(e));
}

}  // namespace parallax
