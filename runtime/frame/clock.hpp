#pragma once
// The one time base of the frame loop: a monotonic clock in nanoseconds. Pose samples,
// wake-ups, vsyncs and display times are all on it, so differences between them are
// meaningful without conversion. Injected everywhere so tests drive time by hand.
#include <cstdint>

namespace parallax {

class Clock {
public:
    virtual ~Clock() = default;
    virtual int64_t now_ns() const = 0;
    // Returns at (or, for a real clock, very shortly after) `deadline_ns`; returns at once
    // when the deadline has passed.
    virtual void sleep_until(int64_t deadline_ns) = 0;
};

// std::chrono::steady_clock (CLOCK_MONOTONIC on Linux, the clock tracking timestamps use).
// Sleeping is coarse sleep plus a short spin: the OS scheduler wakes us up to a millisecond
// late, which at 90 Hz is 9% of the frame, so the last stretch is spent spinning.
class SteadyClock final : public Clock {
public:
    // How long before the deadline the coarse sleep ends and the spin begins.
    explicit SteadyClock(int64_t spin_ns = 1'000'000) : spin_ns_(spin_ns) {}
    int64_t now_ns() const override;
    void sleep_until(int64_t deadline_ns) override;

private:
    int64_t spin_ns_;
};

// Time moves only when told: sleeping jumps to the deadline, advance() models work.
// Used by tests and anything that must be deterministic.
class ManualClock final : public Clock {
public:
    explicit ManualClock(int64_t start_ns = 0) : now_ns_(start_ns) {}
    int64_t now_ns() const override { return now_ns_; }
    void sleep_until(int64_t deadline_ns) override {
        if (deadline_ns > now_ns_) now_ns_ = deadline_ns;
    }
    void advance(int64_t duration_ns) {
        if (duration_ns > 0) now_ns_ += duration_ns;
    }

private:
    int64_t now_ns_;
};

}  // namespace parallax
