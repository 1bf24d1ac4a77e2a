#pragma once
// How many panel pixels the lens gives each render pixel of an eye image (issue 16's
// measure, docs/rendering.md "Lens density"). The panel point at tangent t shows the eye
// image at s = t · g(|t|) · chroma (lens_mesh.hpp, lens_source; green, the channel the
// eye resolves best), a radial map whose Jacobian determinant is
//     |ds/dt| = chroma² · g(ρ) · h'(ρ),   h(ρ) = ρ · g(ρ) = ρ + k1 ρ³ + k2 ρ⁵,  ρ = |t|
// (radial stretch h'·chroma times tangential stretch g·chroma). Panel and eye image span
// the same tangent rectangle and the panel has eye_resolution pixels, so at render scale S
// a render pixel receives |dt/ds| / S² panel pixels: 1 at the centre of a lens without
// chroma at S = 1, less toward the edge where the lens squeezes the image (positive k1),
// and 0 where no panel pixel shows the image at all.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "render/hmd/hmd_profile.hpp"

namespace parallax {

// Panel pixels per render pixel at render scale 1 for the panel point at tangent t
// (inside the lens); the formula above.
double lens_density_at_panel(const LensDistortion& lens, glm::dvec2 t);

// The panel point that shows eye-image point s (green channel): the inverse of the radial
// map by Newton's method on ρ·g(ρ)·chroma = |s|. False where no point inside the lens maps
// there (beyond the fold of a lens with negative coefficients).
bool panel_point_of(const LensDistortion& lens, glm::dvec2 s, glm::dvec2& t);

struct LensDensityMap {
    uint32_t width = 0, height = 0;  // samples per axis over the eye image
    std::vector<float> density;      // row-major, top row first; 0 where the panel does not show it
    float max = 0.0f;
    float min_shown = 0.0f;          // smallest non-zero value
    double shown_fraction = 0.0;     // of the samples: the panel shows them
};

// The map of one eye sampled at width × height points (pixel centres of a width × height
// grid over the eye image), for render scale `render_scale` (> 0).
LensDensityMap lens_density_map(const HmdProfile& hmd, int eye, uint32_t width, uint32_t height,
                                double render_scale = 1.0);

}  // namespace parallax
