#pragma once
// `--msaa N` (render, bench, replay, view): the frame's samples per pixel, replacing the
// scene's antialiasing.msaa (docs/rendering.md, "Anti-aliasing"); and the reports'
// "antialiasing" object, which says what ran.
#include <cstdint>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "render/stereo_renderer.hpp"

namespace parallax {

// `value` 0: the scene's count.
void add_msaa_option(CLI::App& command, uint32_t& value);
// Sets options.msaa when given; the renderer refuses a count the device lacks (exit 2).
void apply_msaa_option(uint32_t value, RendererOptions& options);
// {"msaa", "multisampled_passes", "depth_resolve", "transient_lazily_allocated",
//  "alpha_to_coverage", "post"}
nlohmann::json antialiasing_report(const StereoRenderer& renderer);

}  // namespace parallax
