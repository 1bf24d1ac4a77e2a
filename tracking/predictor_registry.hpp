#pragma once
// The predictor models `parallax predict --model NAME` knows, and which is the default.
#include <memory>
#include <string>
#include <vector>

#include "tracking/pose_predictor.hpp"

namespace parallax {

struct PredictorModelInfo {
    std::string name;
    std::string description;
};

// All models, "hold" first; the default is named by default_predictor_model().
const std::vector<PredictorModelInfo>& predictor_models();
const std::string& default_predictor_model();

// Throws InputError("--model: unknown model 'x' (known: ...)") for an unknown name.
std::unique_ptr<PosePredictor> make_predictor(const std::string& name);

}  // namespace parallax
