#include "runtime/foveation_flag.hpp"

namespace parallax {

void add_foveation_option(CLI::App& command, std::string& value) {
    command.add_option("--foveation", value,
                       "off: every pixel at the eye resolution; fixed: the whole field at the periphery's scale plus "
                       "a full-resolution inset (the scene's \"foveation\" block, else inset 0.5, periphery_scale 0.5, "
                       "blend 0.1); default: the scene's");
}

void apply_foveation_option(const std::string& value, RendererOptions& options) {
    if (!value.empty()) options.foveation = parse_foveation_choice(value);
}

nlohmann::json foveation_report(const StereoRenderer& renderer) {
    const auto& eye_resolution = renderer.hmd().eye_resolution;
    nlohmann::json report{{"mode", renderer.foveation() ? "fixed" : "off"},
                          {"full_resolution_pixels_per_eye", uint64_t(eye_resolution[0]) * eye_resolution[1]}};
    nlohmann::json eyes = nlohmann::json::array();
    for (int e = 0; e < 2; ++e) {
        const ShadedPixels pixels = renderer.shaded_pixels(e);
        nlohmann::json eye{{"shaded_pixels",
                            {{"periphery", pixels.periphery}, {"centre", pixels.centre}, {"total", pixels.total()}}}};
        if (renderer.foveation()) {
            const InsetRegion& r = renderer.inset_regions()[size_t(e)];
            eye["centre"] = {{"x", r.x}, {"y", r.y}, {"width", r.width}, {"height", r.height}};
        }
        eyes.push_back(eye);
    }
    report["eyes"] = eyes;
    if (const auto& f = renderer.foveation()) {
        report["inset"] = f->inset;
        report["periphery_scale"] = f->periphery_scale;
        report["blend"] = f->blend;
    }
    if (const auto regions = renderer.lens_region_triangles(); regions && renderer.foveation())
        report["lens_mesh_triangles"] = {{"periphery", (*regions)[size_t(LensRegion::Periphery)]},
                                         {"band", (*regions)[size_t(LensRegion::Band)]},
                                         {"inset", (*regions)[size_t(LensRegion::Inset)]}};
    return report;
}

}  // namespace parallax
