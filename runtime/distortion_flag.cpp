#include "runtime/distortion_flag.hpp"

namespace parallax {

void add_distortion_option(CLI::App& command, std::string& value, const std::string& extra) {
    std::string help = "Panel pass: mesh (the lens mesh, default) or per-pixel (the per-pixel reference)";
    if (!extra.empty()) help += "; " + extra;
    command.add_option("--distortion", value, help)->capture_default_str();
}

void apply_distortion_option(const std::string& value, RendererOptions& options) {
    options.distortion_path = parse_distortion_path(value);
}

}  // namespace parallax
