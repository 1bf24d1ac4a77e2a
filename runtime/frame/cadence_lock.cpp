#include "runtime/frame/cadence_lock.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace parallax {
namespace {

std::string describe(const char* what, double frame_ms, int divisor, double budget_ms) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s: frame %.1f ms (smoothed + 2 MAD) against the 1/%d budget %.1f ms", what,
                  frame_ms, divisor, budget_ms);
    return buf;
}

}  // namespace

CadenceLock::CadenceLock(const CadenceLockConfig& config) : config_(config) {
    if (config_.max_divisor < 1) throw std::invalid_argument("cadence lock: max_divisor must be at least 1");
    changes_.push_back({0, 1, "initial"});
}

int64_t CadenceLock::budget_ns(int divisor, int64_t one_refresh_budget_ns, int64_t period_ns) {
    return one_refresh_budget_ns + static_cast<int64_t>(divisor - 1) * period_ns;
}

void CadenceLock::apply(int64_t frame_index, int divisor, std::string reason) {
    divisor_ = divisor;
    changes_.push_back({frame_index, divisor, std::move(reason)});
    over_ = false;
    headroom_ = false;
}

int CadenceLock::slower_divisor_for(double cost, int64_t one_refresh_budget_ns, int64_t period_ns) const {
    auto budget = [&](int n) { return static_cast<double>(budget_ns(n, one_refresh_budget_ns, period_ns)); };
    int n = divisor_ + 1;
    while (n < config_.max_divisor && cost > budget(n)) ++n;
    // No divisor up to the limit holds the frame: a lock would only add a late frame to
    // every cycle; the pacer's own integer fraction is then the better cadence.
    return n <= config_.max_divisor && cost <= budget(n) ? n : 0;
}

bool CadenceLock::observe_calibration(const std::vector<int64_t>& floor_frame_ns, int64_t one_refresh_budget_ns,
                                      int64_t period_ns) {
    if (!config_.enabled || floor_frame_ns.empty() || divisor_ >= config_.max_divisor) return false;
    double mean = 0.0;
    for (const int64_t t : floor_frame_ns) mean += static_cast<double>(t);
    mean /= static_cast<double>(floor_frame_ns.size());
    double mad = 0.0;
    for (const int64_t t : floor_frame_ns) mad += std::abs(static_cast<double>(t) - mean);
    mad /= static_cast<double>(floor_frame_ns.size());
    if (mean <= static_cast<double>(budget_ns(divisor_, one_refresh_budget_ns, period_ns))) return false;
    const double cost = mean + config_.jitter_k * mad;
    const int n = slower_divisor_for(cost, one_refresh_budget_ns, period_ns);
    if (n == 0) return false;
    apply(0, n,
          describe("lock from calibration frames", cost * 1e-6, n,
                   static_cast<double>(budget_ns(n, one_refresh_budget_ns, period_ns)) * 1e-6));
    return true;
}

bool CadenceLock::observe(int64_t frame_index, int64_t now_ns, int64_t frame_ns, bool at_quality_floor,
                          int64_t one_refresh_budget_ns, int64_t period_ns) {
    // Frames from above the floor (the governor's descent) say nothing of what the floor
    // costs: the estimate restarts when the floor is reached, so the lock's divisor comes
    // from the floor's own frames (a 60 ms start smoothed into them chose 1/4 for frames
    // that fit 1/2, docs/frame-loop.md "Divisor lock").
    if (at_quality_floor && !at_floor_) {
        cost_ = {};
        jitter_ = {};
        over_ = false;
        headroom_ = false;
    }
    at_floor_ = at_quality_floor;
    const int64_t dt = has_sample_time_ ? now_ns - last_sample_ns_ : 0;
    has_sample_time_ = true;
    last_sample_ns_ = now_ns;
    const double sample = static_cast<double>(frame_ns);
    jitter_.update(cost_.primed ? std::abs(sample - cost_.value) : 0.0, dt, config_.tau_ns);
    cost_.update(sample, dt, config_.tau_ns);
    if (!config_.enabled) return false;

    // What a cadence has to hold: the typical frame plus its spread.
    const double cost = cost_.value + config_.jitter_k * jitter_.value;
    auto budget = [&](int n) { return static_cast<double>(budget_ns(n, one_refresh_budget_ns, period_ns)); };

    // Slower cadence: only when nothing else can make the frame cheaper, and only when the
    // typical frame itself is over (its spread alone is what the pacer's margin is for).
    const bool over =
        at_quality_floor && divisor_ < config_.max_divisor && cost_.value > budget(divisor_);
    if (!over) {
        over_ = false;
    } else if (!over_) {
        over_ = true;
        over_since_ns_ = now_ns;
    }
    if (over_ && now_ns - over_since_ns_ >= config_.lock_hold_ns) {
        if (const int n = slower_divisor_for(cost, one_refresh_budget_ns, period_ns)) {
            apply(frame_index, n, describe("lock", cost * 1e-6, n, budget(n) * 1e-6));
            return true;
        }
    }

    // Faster cadence: the fastest that is predicted under the unlock line, held for a while
    // (a different target restarts the hold).
    int faster = divisor_;
    for (int n = 1; n < divisor_; ++n) {
        if (cost <= config_.unlock_below * budget(n)) {
            faster = n;
            break;
        }
    }
    if (faster == divisor_) {
        headroom_ = false;
    } else if (!headroom_ || headroom_divisor_ != faster) {
        headroom_ = true;
        headroom_since_ns_ = now_ns;
        headroom_divisor_ = faster;
    }
    if (headroom_ && now_ns - headroom_since_ns_ >= config_.unlock_hold_ns) {
        const int from = divisor_;
        apply(frame_index, faster, describe(faster == 1 ? "unlock" : "relock", cost * 1e-6, from, budget(faster) * 1e-6));
        return true;
    }
    return false;
}

}  // namespace parallax
