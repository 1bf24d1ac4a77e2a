#pragma once
// Pose prediction: given the samples seen so far, the pose expected at a later time.
// Every model obeys the same numeric contract (tests/tracking/pose_predictor_test.cpp):
//  - predicting at the last sample's own time returns that sample's pose exactly;
//  - a target before the last sample is refused (std::invalid_argument);
//  - only differences of int64 timestamps are ever converted to double, so clocks near
//    2^63 ns predict exactly like clocks near 0;
//  - orientations come back unit length, however many steps were taken;
//  - a sample at the same time as the previous one (dt = 0, a source that stamps twice)
//    is a second measurement of that instant, never a division by zero;
//  - a sample with a non-finite number or a quaternion off unit length by more than
//    kMaxQuaternionNormError (a live source gone wrong) is rejected: the model keeps its
//    last good state, predicts from it, and counts the rejection (rejected_samples()).
#include <cstdint>
#include <optional>
#include <string>

#include "tracking/pose.hpp"

namespace parallax {

// World-frame motion: q(t + dt) = exp(angular_velocity * dt) * q(t).
struct Motion {
    glm::dvec3 angular_velocity{0.0};  // rad/s, world frame
    glm::dvec3 linear_velocity{0.0};   // m/s, world frame
};

// Applies `motion` for `dt_s` seconds (dt_s >= 0) to `pose`.
Pose extrapolate(const Pose& pose, const Motion& motion, double dt_s);

// Seconds from `from_ns` to `to_ns`; throws std::invalid_argument when to_ns < from_ns
// (negative prediction horizon) and std::overflow_error when the difference is not
// representable. Exact for any pair of int64 times.
double horizon_seconds(int64_t from_ns, int64_t to_ns);

class PosePredictor {
public:
    virtual ~PosePredictor() = default;
    virtual std::string name() const = 0;
    // Adds a sample; its t_ns must not be before the previous sample's
    // (std::invalid_argument otherwise). Returns false when the sample was rejected as
    // invalid (see above); the state is then unchanged.
    virtual bool observe(const PoseSample& sample) = 0;
    // The pose expected at target_ns (>= last observed t_ns). Without samples: identity.
    virtual Pose predict(int64_t target_ns) const = 0;
    virtual void reset() = 0;
    // Samples refused as invalid since construction or reset (reports show it).
    virtual uint64_t rejected_samples() const = 0;
};

// Same tolerance as the trace reader's (docs/tracking.md, "Trace format").
inline constexpr double kMaxQuaternionNormError = 1e-3;
// A finite position and a finite quaternion within kMaxQuaternionNormError of unit length.
bool is_valid_pose(const Pose& pose);

// Shared bookkeeping: keeps the last sample and enforces the timestamp contract.
class PredictorBase : public PosePredictor {
public:
    bool observe(const PoseSample& sample) final;
    Pose predict(int64_t target_ns) const final;
    void reset() final;
    uint64_t rejected_samples() const final { return rejected_; }

protected:
    virtual void on_observe(const PoseSample& sample) = 0;
    virtual void on_reset() = 0;
    // on_observe gets valid samples only; sample.t_ns may equal last()->t_ns (dt = 0).
    // The pose dt_s > 0 seconds after `last` under the model's current motion estimate.
    virtual Pose extrapolate_last(const Pose& last, double dt_s) const = 0;
    const std::optional<PoseSample>& last() const { return last_; }

private:
    std::optional<PoseSample> last_;
    uint64_t rejected_ = 0;
};

}  // namespace parallax
