#pragma once
// Scene sources: a .gltf / .glb file, a scene file (.json, docs/formats.md), or the
// embedded default. All throw InputError("<file>: <problem>") on bad input.
#include <filesystem>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "render/scene/scene.hpp"

namespace parallax {

Scene load_scene(const std::filesystem::path& file);
Scene load_gltf(const std::filesystem::path& file);
Scene load_scene_file(const std::filesystem::path& file);
// A scene file's "effects" block alone, read as strictly (errors name `source` and the
// JSON path under `path`): what another file (a budget case) may set in its place.
Effects parse_effects(const nlohmann::json& value, const std::string& source, const std::string& path);

// Built by code: procedural geometry (0.3 m to 50 m), an analytic sky, one sun.
Scene make_default_scene();

// Writes a scene's geometry and materials as glTF 2.0 (.glb or .gltf by extension),
// so that the project's own output can be checked by the Khronos glTF-Validator.
void write_gltf(const Scene& scene, const std::filesystem::path& file);

}  // namespace parallax
