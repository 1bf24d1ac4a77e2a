// `parallax hmd list` and `parallax hmd show NAME|FILE`: what headsets the renderer knows,
// and the exact profile (after validation) it would use; `--lens-mesh` measures the lens
// mesh's geometric error against the per-pixel formula at each density (render/lens_mesh.hpp);
// `--density FILE.png` draws how many panel pixels each render pixel gets (render/lens_density.hpp).
#include <cstdio>
#include <memory>
#include <string>

#include "render/hmd/hmd_profile.hpp"
#include "render/lens_density.hpp"
#include "render/lens_mesh.hpp"
#include "base/input_error.hpp"
#include "runtime/lens_density_plot.hpp"
#include "runtime/output_files.hpp"
#include "runtime/commands/command.hpp"

namespace parallax {
namespace {

void print_list() {
    for (const std::string& name : builtin_hmd_names()) {
        const HmdProfile p = resolve_hmd(name);
        std::printf("%-12s %5.0f Hz  %ux%u per eye%s\n", name.c_str(), p.refresh_hz,
                    p.eye_resolution[0], p.eye_resolution[1],
                    name == default_hmd_name() ? "  (default)" : "");
    }
}

nlohmann::json lens_mesh_report(const HmdProfile& hmd) {
    nlohmann::json densities = nlohmann::json::array();
    for (uint32_t cells : lens_mesh_density_ladder()) {
        const LensMeshError e = measure_lens_mesh_error(hmd, build_lens_mesh(hmd, cells));
        densities.push_back({{"cells", cells},
                             {"triangles", e.triangles},
                             {"max_px", {e.max_px[0], e.max_px[1], e.max_px[2]}},
                             {"p99_px", {e.p99_px[0], e.p99_px[1], e.p99_px[2]}},
                             {"within_limit", e.worst_px() <= kLensMeshMaxErrorPx},
                             {"lit_pixels", e.lit_pixels},
                             {"uncovered_lit_pixels", e.uncovered_lit_pixels},
                             {"panel_pixels", e.panel_pixels}});
    }
    return {{"hmd", hmd.name},
            {"default_cells", kDefaultLensMeshCells},
            {"max_error_px", kLensMeshMaxErrorPx},
            {"error", "panel pixels between where the mesh and the per-pixel formula put the same image point, "
                      "per channel (R, G, B), over the panel pixels that channel lights"},
            {"densities", densities}};
}

void write_density(const HmdProfile& hmd, const std::string& file, double scale) {
    if (!(scale > 0.0 && scale <= 4.0)) throw InputError("--scale: expected a render scale in (0, 4], got " + std::to_string(scale));
    OutputFiles files;
    files.add(file, [&](const std::filesystem::path& p) { write_lens_density_plot(p, hmd, scale); });
    files.commit();
    for (int eye = 0; eye < 2; ++eye) {
        const LensDensityMap m = lens_density_map(hmd, eye, hmd.eye_resolution[0] / 4, hmd.eye_resolution[1] / 4, scale);
        std::printf("%s eye: panel pixels per render pixel max %.3f, min where shown %.3f; the panel shows %.1f%% of the eye image\n",
                    eye == 0 ? "left" : "right", m.max, m.min_shown, 100.0 * m.shown_fraction);
    }
    std::printf("  %s\n", file.c_str());
}

}  // namespace

void register_hmd_command(CLI::App& app, CommandResult& result) {
    CLI::App* hmd = app.add_subcommand("hmd", "Headset profiles: list the built-ins, print one as JSON");
    hmd->require_subcommand(1);

    CLI::App* list = hmd->add_subcommand("list", "List the built-in headset profiles");
    list->callback([&result] {
        print_list();
        result.exit_code = 0;
    });

    // Owned by the callback so the option's storage lives as long as the command tree.
    auto profile = std::make_shared<std::string>();
    auto lens_mesh = std::make_shared<bool>(false);
    CLI::App* show = hmd->add_subcommand("show", "Print a built-in or a profile file as validated JSON");
    show->add_option("profile", *profile, "Built-in name or path to a profile .json")->required();
    show->add_flag("--lens-mesh", *lens_mesh,
                   "Instead: the lens mesh's error against the per-pixel formula (max, p99 panel pixels per channel) per density");
    auto density = std::make_shared<std::string>();
    auto scale = std::make_shared<double>(1.0);
    show->add_option("--density", *density,
                     "Instead: write a PNG of how many panel pixels the lens gives each render pixel, per eye");
    show->add_option("--scale", *scale, "With --density: the render scale (render pixels per panel pixel per axis)");
    show->callback([profile, lens_mesh, density, scale, &result] {
        const HmdProfile hmd = resolve_hmd(*profile);
        if (!density->empty()) {
            write_density(hmd, *density, *scale);
            result.exit_code = 0;
            return;
        }
        std::printf("%s\n", (*lens_mesh ? lens_mesh_report(hmd) : to_json(hmd)).dump(2).c_str());
        result.exit_code = 0;
    });
}

}  // namespace parallax
