#include "tracking/device_clock.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {

int64_t DeviceClock::unwrap_us(uint32_t device_us) {
    if (last_us_) unwrapped_us_ += static_cast<uint32_t>(device_us - *last_us_);  // modular step
    last_us_ = device_us;
    return unwrapped_us_ * 1000;
}

int64_t DeviceClock::observe(int64_t device_ns, int64_t host_receive_ns) {
    const int64_t observed = host_receive_ns - device_ns;
    if (!offset_ns_) {
        offset_ns_ = observed;
    } else {
        const int64_t step = std::max<int64_t>(device_ns - last_device_ns_, 0);
        const auto slack = static_cast<int64_t>(std::llround(max_drift_ * static_cast<double>(step)));
        offset_ns_ = std::min(*offset_ns_ + slack, observed);
    }
    last_device_ns_ = device_ns;
    return device_ns + *offset_ns_;
}

void DeviceClock::reset() {
    last_us_.reset();
    unwrapped_us_ = 0;
    offset_ns_.reset();
    last_device_ns_ = 0;
}

}  // namespace parallax
