#include "tracking/predictor_registry.hpp"

#include <functional>

#include "base/input_error.hpp"
#include "tracking/constant_velocity_predictor.hpp"
#include "tracking/hold_predictor.hpp"
#include "tracking/imm_predictor.hpp"
#include "tracking/kalman_predictor.hpp"
#include "tracking/predictor_params.hpp"
#include "tracking/regression_predictor.hpp"

namespace parallax {
namespace {

struct ModelEntry {
    PredictorModelInfo info;
    std::function<std::unique_ptr<PosePredictor>()> make;
};

const std::vector<ModelEntry>& entries() {
    // Function-local constant table: built once, immutable, no mutable global state.
    static const std::vector<ModelEntry> table = {
        {{"hold", "no prediction: the last pose (baseline)"}, [] { return std::make_unique<HoldPredictor>(); }},
        {{"const-velocity", "constant angular + linear velocity from the last two samples"},
         [] { return std::make_unique<ConstantVelocityPredictor>(); }},
        {{"lsq-accel", "weighted least-squares velocity + acceleration over 100 ms, noise-shrunk, acceleration damped (Ta = 20 ms)"},
         [] { return std::make_unique<RegressionPredictor>("lsq-accel"); }},
        {{"lsq-velocity", "weighted least-squares velocity over 40 ms, noise-shrunk, no acceleration term"},
         [] {
             RegressionConfig c;
             c.quadratic = false;
             c.window_ns = 40'000'000;
             return std::make_unique<RegressionPredictor>("lsq-velocity", c);
         }},
        {{"kalman-cv", "error-state Kalman filter on SO(3) + position, constant velocity, innovation-adapted noise"},
         [] { return std::make_unique<KalmanPredictor>("kalman-cv", kalman_cv_config()); }},
        {{"kalman-ca", "error-state Kalman filter on SO(3) + position, constant (decaying) acceleration, innovation-adapted noise"},
         [] { return std::make_unique<KalmanPredictor>("kalman-ca", kalman_ca_config()); }},
        {{"imm", "interacting multiple models: still / smooth pursuit / fast turn Kalman filters, adaptive measurement noise"},
         [] { return std::make_unique<ImmPredictor>("imm", imm_config()); }},
    };
    return table;
}

}  // namespace

const std::vector<PredictorModelInfo>& predictor_models() {
    static const std::vector<PredictorModelInfo> infos = [] {
        std::vector<PredictorModelInfo> v;
        for (const auto& e : entries()) v.push_back(e.info);
        return v;
    }();
    return infos;
}

const std::string& default_predictor_model() {
    // The lowest measure of issue 13 over every shared trace (predictor_tuning.hpp;
    // docs/tracking.md, "Why imm is the default").
    static const std::string name = "imm";
    return name;
}

std::unique_ptr<PosePredictor> make_predictor(const std::string& name) {
    std::string known;
    for (const auto& e : entries()) {
        if (e.info.name == name) return e.make();
        known += (known.empty() ? "" : ", ") + e.info.name;
    }
    throw InputError("--model: unknown model '" + name + "' (known: " + known + ")");
}

}  // namespace parallax
