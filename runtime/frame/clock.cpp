#include "runtime/frame/clock.hpp"

#include <chrono>
#include <thread>

namespace parallax {

int64_t SteadyClock::now_ns() const {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

void SteadyClock::sleep_until(int64_t deadline_ns) {
    const int64_t coarse_until = deadline_ns - spin_ns_;
    if (now_ns() < coarse_until) {
        std::this_thread::sleep_until(std::chrono::steady_clock::time_point(
            std::chrono::nanoseconds(coarse_until)));
    }
    // Spin with yield: keeps the core available to the other threads on a busy machine
    // while still returning within microseconds of the deadline.
    while (now_ns() < deadline_ns) std::this_thread::yield();
}

}  // namespace parallax
