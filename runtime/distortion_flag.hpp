#pragma once
// `--distortion mesh|per-pixel` (render, bench, replay, view): which panel pass distorts
// (render/stereo_renderer.hpp DistortionPath; docs/rendering.md, "Lens mesh").
#include <string>

#include <CLI/CLI.hpp>

#include "render/stereo_renderer.hpp"

namespace parallax {

// `extra` names one more accepted value for the help text (bench's "both").
void add_distortion_option(CLI::App& command, std::string& value, const std::string& extra = "");
// Sets options.distortion_path; throws InputError (exit 2) for an unknown value.
void apply_distortion_option(const std::string& value, RendererOptions& options);

}  // namespace parallax
