#pragma once
// The no-prediction baseline: the last pose, held. Its error is the motion during the
// horizon; every other model is judged against it.
#include "tracking/pose_predictor.hpp"

namespace parallax {

class HoldPredictor final : public PredictorBase {
public:
    std::string name() const override { return "hold"; }

protected:
    void on_observe(const PoseSample&) override {}
    Pose extrapolate_last(const Pose& last, double) const override { return last; }
    void on_reset() override {}
};

}  // namespace parallax
