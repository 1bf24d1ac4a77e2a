#pragma once
// Structural validation of glTF JSON before tinygltf sees it: types, required properties,
// value ranges, index references, buffer-view and accessor byte ranges (glTF 2.0 schema
// and the checks glTF-Validator reports as errors). Unknown properties are accepted, as
// the specification requires. Throws InputError("<source>: <JSON pointer>: <problem>").
#include <string>

#include <nlohmann/json.hpp>

namespace parallax {

void check_gltf_json(const nlohmann::json& root, const std::string& source);

}  // namespace parallax
