#pragma once
// `--foveation off|fixed` (render, bench, replay): whether the frames render foveated,
// replacing the scene's "foveation" block (docs/rendering.md, "Foveated rendering"); and the
// reports' "foveation" object, which says what ran and how many pixels each eye shaded.
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "render/stereo_renderer.hpp"

namespace parallax {

// `value` empty: the scene's.
void add_foveation_option(CLI::App& command, std::string& value);
// Sets options.foveation when given; anything but off/fixed is bad input (exit 2).
void apply_foveation_option(const std::string& value, RendererOptions& options);
// {"mode": "off"|"fixed", "inset", "periphery_scale", "blend", "eyes": [{"centre": {x, y,
//  width, height}, "shaded_pixels": {"periphery", "centre", "total"}}, ...],
//  "full_resolution_pixels_per_eye", "lens_mesh_triangles": {"periphery", "band", "inset"}}
nlohmann::json foveation_report(const StereoRenderer& renderer);

}  // namespace parallax
