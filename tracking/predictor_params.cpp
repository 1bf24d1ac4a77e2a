#include "tracking/predictor_params.hpp"

#include <stdexcept>

#include "base/input_error.hpp"

namespace parallax {
namespace {

// Position process noise relative to rotation: an eye ~0.1 m from the neck's pivot moves
// ~0.1 m per radian, so its noise density is (0.1 m/rad)^2 times the rotation's.
constexpr double kPositionPerRotation2 = 0.01;

// Measurement noise bounds: 0.001 .. 3 deg and 1 um .. 3 cm (1 sigma); the start values
// are typical of a headset's own tracking (0.05 deg, 0.3 mm).
NoiseAdaptation rotation_noise(double forgetting, bool adapt_process) {
    NoiseAdaptation n;
    n.forgetting = forgetting;
    n.initial_r = 7.6e-7;
    n.min_r = 3e-10;
    n.max_r = 2.7e-3;
    n.adapt_process = adapt_process;
    return n;
}
NoiseAdaptation position_noise(double forgetting, bool adapt_process) {
    NoiseAdaptation n;
    n.forgetting = forgetting;
    n.initial_r = 9e-8;
    n.min_r = 1e-12;
    n.max_r = 9e-4;
    n.adapt_process = adapt_process;
    return n;
}

PoseKalmanModel pose_model(bool acceleration, double q, double velocity_decay_s, double accel_decay_s,
                           double predict_accel_decay_s = -1.0) {
    PoseKalmanModel m;
    m.rotation = {acceleration, q, velocity_decay_s, accel_decay_s, predict_accel_decay_s};
    m.position = {acceleration, q * kPositionPerRotation2, velocity_decay_s, accel_decay_s, predict_accel_decay_s};
    return m;
}

// --- The searched values, written by scripts/tune_predictors.py (which runs
//       parallax predict --tune --trace <every ../shared/data/traces/*.csv>
//     and copies the result here; docs/tracking.md, "Choosing the parameters"). The
//     ranges are the search's bounds. Do not edit the values by hand.
// BEGIN TUNED PARAMETERS
ParamList cv_params() {
    return {
        {"q", 100000, 0.01, 1e5, true},          // white angular acceleration density, rad^2/s^3
        {"anchor", 0, 0.0, 1.0, false},      // blend_poses t: 0 filtered pose, 1 last sample
        {"forgetting", 0.855063, 0.8, 0.9999, false},
    };
}
ParamList ca_params() {
    return {
        {"q", 1, 1.0, 1e7, true},         // white angular jerk density, rad^2/s^5
        {"accel_decay_s", 0.00475683, 0.001, 1.0, true},
        {"anchor", 0, 0.0, 1.0, false},
        {"forgetting", 0.986247, 0.8, 0.9999, false},
    };
}
ParamList imm_params() {
    return {
        {"still_q_ratio", 0.00176777, 1e-6, 0.01, true},  // still's q / pursuit's: "still" is >= 100x stiffer
        {"still_velocity_decay_s", 0.0594604, 0.005, 2.0, true},
        {"pursuit_q", 0.110486, 0.01, 1e5, true},  // CV, rad^2/s^3
        {"turn_q", 185.813, 1.0, 1e7, true},       // CA, rad^2/s^5
        {"turn_accel_decay_s", 0.840896, 0.001, 1.0, true},
        {"turn_predict_accel_decay_s", 0.0672716, 0.001, 1.0, true},
        {"switch_rate_hz", 3.99999, 0.01, 50.0, true},
        {"anchor", 0, 0.0, 1.0, false},
        {"forgetting", 0.911284, 0.8, 0.9999, false},
    };
}
// END TUNED PARAMETERS

double param(const ParamList& params, const std::string& name) {
    for (const TunableParam& p : params)
        if (p.name == name) return p.value;
    throw std::invalid_argument("predictor parameter '" + name + "' missing");
}

}  // namespace

const std::vector<std::string>& tunable_models() {
    static const std::vector<std::string> models = {"kalman-cv", "kalman-ca", "imm"};
    return models;
}

ParamList model_params(const std::string& model) {
    if (model == "kalman-cv") return cv_params();
    if (model == "kalman-ca") return ca_params();
    if (model == "imm") return imm_params();
    throw InputError("--tune-model: '" + model + "' has no tunable parameters (kalman-cv, kalman-ca, imm)");
}

KalmanConfig kalman_cv_config(const ParamList& p) {
    KalmanConfig c;
    c.model = pose_model(false, param(p, "q"), 0.0, 0.0);
    c.rotation_noise = rotation_noise(param(p, "forgetting"), true);
    c.position_noise = position_noise(param(p, "forgetting"), true);
    c.anchor_to_sample = param(p, "anchor");
    return c;
}

KalmanConfig kalman_ca_config(const ParamList& p) {
    KalmanConfig c;
    c.model = pose_model(true, param(p, "q"), 0.0, param(p, "accel_decay_s"));
    c.rotation_noise = rotation_noise(param(p, "forgetting"), true);
    c.position_noise = position_noise(param(p, "forgetting"), true);
    c.anchor_to_sample = param(p, "anchor");
    return c;
}

ImmConfig imm_config(const ParamList& p) {
    ImmConfig c;
    c.modes[0] = pose_model(false, param(p, "pursuit_q") * param(p, "still_q_ratio"), param(p, "still_velocity_decay_s"), 0.0);
    c.modes[1] = pose_model(false, param(p, "pursuit_q"), 0.0, 0.0);
    c.modes[2] = pose_model(true, param(p, "turn_q"), 0.0, param(p, "turn_accel_decay_s"),
                            param(p, "turn_predict_accel_decay_s"));
    c.switch_rate_hz = param(p, "switch_rate_hz");
    c.rotation_noise = rotation_noise(param(p, "forgetting"), false);
    c.position_noise = position_noise(param(p, "forgetting"), false);
    c.anchor_to_sample = param(p, "anchor");
    return c;
}

std::unique_ptr<PosePredictor> make_predictor_with(const std::string& model, const ParamList& params) {
    if (model == "kalman-cv") return std::make_unique<KalmanPredictor>(model, kalman_cv_config(params));
    if (model == "kalman-ca") return std::make_unique<KalmanPredictor>(model, kalman_ca_config(params));
    if (model == "imm") return std::make_unique<ImmPredictor>(model, imm_config(params));
    throw InputError("--tune-model: '" + model + "' has no tunable parameters (kalman-cv, kalman-ca, imm)");
}

}  // namespace parallax
