#pragma once
// Constant angular and linear velocity from the last two samples: the field's classic
// default (LaValle et al. 2014 "Head tracking for the Oculus Rift", Monado's
// m_predict). It differentiates raw samples, so sample noise and timestamp jitter go
// straight into the velocity and are multiplied by the horizon.
#include "tracking/pose_predictor.hpp"

namespace parallax {

class ConstantVelocityPredictor final : public PredictorBase {
public:
    std::string name() const override { return "const-velocity"; }

protected:
    void on_observe(const PoseSample& sample) override;
    Pose extrapolate_last(const Pose& last, double dt_s) const override { return extrapolate(last, motion_, dt_s); }
    void on_reset() override { motion_ = {}; }

private:
    Motion motion_;
};

}  // namespace parallax
