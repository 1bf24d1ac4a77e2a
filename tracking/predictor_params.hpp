#pragma once
// The Kalman family's free parameters, one named list per model, with the range the
// search may try (`parallax predict --tune`, tracking/predictor_tuning.hpp). The values in
// predictor_params.cpp are the search's result on the shared traces; the registry builds
// kalman-cv, kalman-ca and imm from them, and nothing else sets them.
#include <memory>
#include <string>
#include <vector>

#include "tracking/imm_predictor.hpp"
#include "tracking/kalman_predictor.hpp"

namespace parallax {

struct TunableParam {
    std::string name;
    double value = 0.0;
    double lo = 0.0, hi = 0.0;  // search range
    bool log_scale = false;     // search steps are ratios, not differences
};
using ParamList = std::vector<TunableParam>;

// The models with tunable parameters: "kalman-cv", "kalman-ca", "imm".
const std::vector<std::string>& tunable_models();
// The committed values; InputError for a model without parameters.
ParamList model_params(const std::string& model);
// A predictor of `model` built from `params` (names as model_params gives them).
std::unique_ptr<PosePredictor> make_predictor_with(const std::string& model, const ParamList& params);

KalmanConfig kalman_cv_config(const ParamList& params);
KalmanConfig kalman_ca_config(const ParamList& params);
ImmConfig imm_config(const ParamList& params);
inline KalmanConfig kalman_cv_config() { return kalman_cv_config(model_params("kalman-cv")); }
inline KalmanConfig kalman_ca_config() { return kalman_ca_config(model_params("kalman-ca")); }
inline ImmConfig imm_config() { return imm_config(model_params("imm")); }

}  // namespace parallax
