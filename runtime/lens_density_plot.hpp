#pragma once
// `parallax hmd show NAME --density FILE.png`: both eyes' lens density maps
// (render/lens_density.hpp) side by side in one colour scale, with a title, eye labels, a
// colour bar with its ticks and unit, and a legend entry for what the panel never shows.
#include <filesystem>
#include <string>

#include "render/hmd/hmd_profile.hpp"
#include "runtime/frame/plot_canvas.hpp"

namespace parallax {

struct LensDensityPlot {
    RgbaImage image;
    PlotRect title;     // where the title was drawn (tests look for its ink)
    PlotRect eyes[2];   // the two maps
    PlotRect colour_bar;
};

// `eye_width` samples per eye horizontally (the height follows the eye's aspect).
LensDensityPlot draw_lens_density_plot(const HmdProfile& hmd, double render_scale, int eye_width = 320);
void write_lens_density_plot(const std::filesystem::path& path, const HmdProfile& hmd, double render_scale);

}  // namespace parallax
