#include "render/lens_density.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "render/lens_mesh.hpp"

namespace parallax {

double lens_density_at_panel(const LensDistortion& lens, glm::dvec2 t) {
    const double r2 = glm::dot(t, t);
    const double g = 1.0 + lens.k1 * r2 + lens.k2 * r2 * r2;
    const double h_prime = 1.0 + 3.0 * lens.k1 * r2 + 5.0 * lens.k2 * r2 * r2;
    const double c = lens.chroma[1];
    return 1.0 / (c * c * g * h_prime);
}

bool panel_point_of(const LensDistortion& lens, glm::dvec2 s, glm::dvec2& t) {
    const double c = lens.chroma[1];
    const double target = glm::length(s) / c;  // ρ·g(ρ) must equal this
    if (target == 0.0) {
        t = {0.0, 0.0};
        return true;
    }
    // h(ρ) = ρ + k1 ρ³ + k2 ρ⁵ rises from 0 while h' > 0 (inside the lens): Newton from the
    // undistorted radius converges there; a step that leaves the rising part means there is
    // no solution inside the lens.
    double rho = target;
    for (int i = 0; i < 50; ++i) {
        const double r2 = rho * rho;
        const double h = rho * (1.0 + lens.k1 * r2 + lens.k2 * r2 * r2);
        const double h_prime = 1.0 + 3.0 * lens.k1 * r2 + 5.0 * lens.k2 * r2 * r2;
        if (!(h_prime > 0.0)) return false;
        const double step = (h - target) / h_prime;
        rho = std::max(rho - step, 0.5 * rho);  // never past 0 or far back: the root is positive
        if (std::abs(step) <= 1e-13 * std::max(1.0, rho)) break;
    }
    const double r2 = rho * rho;
    if (std::abs(rho * (1.0 + lens.k1 * r2 + lens.k2 * r2 * r2) - target) > 1e-9 * std::max(1.0, target)) return false;
    t = s * (rho / glm::length(s));
    return inside_lens(lens, t);
}

LensDensityMap lens_density_map(const HmdProfile& hmd, int eye, uint32_t width, uint32_t height, double render_scale) {
    if (width == 0 || height == 0 || !(render_scale > 0.0) || eye < 0 || eye > 1)
        throw std::invalid_argument("lens density map: a non-empty grid, an eye 0 or 1 and a positive render scale");
    const TangentRect rect = TangentRect::of(hmd.fov[size_t(eye)]);
    LensDensityMap map;
    map.width = width;
    map.height = height;
    map.density.assign(size_t(width) * height, 0.0f);
    map.min_shown = 0.0f;
    size_t shown = 0;
    const double per_render_pixel = 1.0 / (render_scale * render_scale);
    for (uint32_t y = 0; y < height; ++y) {
        for (uint32_t x = 0; x < width; ++x) {
            const glm::dvec2 s{rect.left + (rect.right - rect.left) * (x + 0.5) / width,
                               rect.up + (rect.down - rect.up) * (y + 0.5) / height};
            glm::dvec2 t;
            // Shown when some panel pixel (inside the panel's rectangle and the lens) maps here.
            if (!panel_point_of(hmd.distortion, s, t) || !rect.contains(glm::vec2(t))) continue;
            const float d = float(lens_density_at_panel(hmd.distortion, t) * per_render_pixel);
            map.density[size_t(y) * width + x] = d;
            map.max = std::max(map.max, d);
            map.min_shown = shown == 0 ? d : std::min(map.min_shown, d);
            ++shown;
        }
    }
    map.shown_fraction = double(shown) / double(map.density.size());
    return map;
}

}  // namespace parallax
