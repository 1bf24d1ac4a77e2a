#include "runtime/antialiasing_flag.hpp"

namespace parallax {

void add_msaa_option(CLI::App& command, uint32_t& value) {
    command.add_option("--msaa", value,
                       "MSAA samples per pixel of the geometry passes (1: off; the device's counts, lavapipe 1 and 4; "
                       "default: the scene's antialiasing.msaa, else 1)");
}

void apply_msaa_option(uint32_t value, RendererOptions& options) {
    if (value != 0) options.msaa = value;
}

nlohmann::json antialiasing_report(const StereoRenderer& renderer) {
    const bool ms = renderer.msaa_samples() > 1;
    return {{"msaa", renderer.msaa_samples()},
            {"multisampled_passes", renderer.multisampled_passes()},
            {"depth_resolve", ms ? to_string(renderer.depth_resolve_mode()) : "none"},
            {"transient_lazily_allocated", renderer.transient_lazily_allocated()},
            {"alpha_to_coverage", renderer.alpha_to_coverage()},
            {"specular", renderer.specular_antialiasing()},
            {"post", to_string(renderer.post_filter())}};
}

}  // namespace parallax
