#pragma once
// What the foveation tests share (tests/render/foveation_test.cpp, foveation_effects_test.cpp,
// foveation_antialiasing_test.cpp): the renderer options of a plain and a foveated frame, the
// multiview right-eye skip, and which panel pixels lie in the inset, the seam band or the
// periphery, computed from the lens formula apart from the renderer, so a wrong inset
// position cannot agree with itself.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "render/hmd/hmd_profile.hpp"
#include "render/scene/foveation.hpp"
#include "render/stereo_renderer.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {

inline RendererOptions options_for(StereoMode mode) {
    RendererOptions options;
    options.stereo = mode;
    return options;
}

inline RendererOptions foveated(StereoMode mode, const Foveation& settings) {
    RendererOptions options = options_for(mode);
    options.foveation = FoveationChoice::Fixed;
    options.foveation_settings = settings;
    return options;
}

// Multiview's right eye is judged only where the device renders view 1 correctly.
inline bool skip_multiview_right_eye(vk::VulkanContext& ctx, StereoMode mode, int eye, std::string& reason) {
    if (mode != StereoMode::Multiview || eye != 1) return false;
    const auto why = multiview_view1_skip_reason(ctx);
    if (why) reason = *why;
    return why.has_value();
}

struct Tangents {
    double left, right, up, down;
    explicit Tangents(const EyeFov& f)
        : left(std::tan(double(f.angle_left))), right(std::tan(double(f.angle_right))),
          up(std::tan(double(f.angle_up))), down(std::tan(double(f.angle_down))) {}
};

// Where panel pixel (col, row) of `eye` falls relative to the inset, per channel (the lens
// formula, written out again): the signed distance to the inset's nearer border in units of
// its extent (negative outside), and whether the field shows the direction at all.
struct PanelPlace {
    double edge[3];
    bool inside_field = true;
};

inline PanelPlace panel_place(const HmdProfile& hmd, int eye, const Foveation& f, uint32_t col, uint32_t row) {
    const Tangents tan(hmd.fov[eye]);
    const uint32_t w = hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    // The inset's pixel rectangle, as the renderer must place it: round(inset × size)
    // pixels centred on the lens axis (tangent 0) and kept inside the image.
    const auto span = [&](uint32_t pixels, double axis_px) {
        const double size = std::max(1.0, std::round(pixels * double(f.inset)));
        const double first = std::clamp(std::round(axis_px - 0.5 * size), 0.0, pixels - size);
        return std::pair{first, size};
    };
    const auto [x0, iw] = span(w, -tan.left / (tan.right - tan.left) * w);
    const auto [y0, ih] = span(h, tan.up / (tan.up - tan.down) * h);
    const glm::dvec2 t{tan.left + (tan.right - tan.left) * (col + 0.5) / w, tan.up + (tan.down - tan.up) * (row + 0.5) / h};
    const double r2 = t.x * t.x + t.y * t.y;
    PanelPlace place;
    for (int c = 0; c < 3; ++c) {
        const glm::dvec2 q =
            t * ((1.0 + hmd.distortion.k1 * r2 + hmd.distortion.k2 * r2 * r2) * double(hmd.distortion.chroma[c]));
        const double u = (q.x - tan.left) / (tan.right - tan.left), v = (tan.up - q.y) / (tan.up - tan.down);
        if (u < 0.0 || u > 1.0 || v < 0.0 || v > 1.0) place.inside_field = false;
        const double iu = (u * w - x0) / iw, iv = (v * h - y0) / ih;
        place.edge[c] = std::min(std::min(iu, 1.0 - iu), std::min(iv, 1.0 - iv));
    }
    return place;
}

inline double min_edge(const PanelPlace& p) { return std::min({p.edge[0], p.edge[1], p.edge[2]}); }
inline double max_edge(const PanelPlace& p) { return std::max({p.edge[0], p.edge[1], p.edge[2]}); }

// Mean over RGB of |a − b| at one pixel, in 1/255 steps.
inline double rgb_difference(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b, size_t pixel) {
    double sum = 0.0;
    for (int c = 0; c < 3; ++c) sum += std::abs(int(a[4 * pixel + c]) - int(b[4 * pixel + c]));
    return sum / 3.0;
}

}  // namespace parallax::testing
