#pragma once
// A parsed, checked glTF model -> Scene: materials and textures, the node hierarchy
// flattened into instances, KHR_lights_punctual lights placed by their nodes.
#include <string>

#include <nlohmann/json.hpp>
#include <tiny_gltf.h>

#include "render/scene/scene.hpp"

namespace parallax {

// `root` is the checked JSON the model was parsed from (for the node -> light links).
Scene build_scene_from_gltf(tinygltf::Model& model, const nlohmann::json& root, const std::string& source);

}  // namespace parallax
