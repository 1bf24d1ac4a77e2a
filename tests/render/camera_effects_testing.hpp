#pragma once
// What the depth-of-field and motion-blur tests share: square eyes of ±0.5 rad looking
// down −Z, a plane facing them with a vertical step edge in its emitted radiance (bright
// left half, dim right half), and the row profile across that edge.
#include <cmath>
#include <vector>

#include "tests/render/glare_testing.hpp"

namespace parallax::testing {

constexpr EyeFov kCameraTestFov{-0.5f, 0.5f, 0.5f, -0.5f};
constexpr float kStepBright = 1.0f;
constexpr float kStepDim = 0.1f;

// `size` px per eye; no IPD, so both eyes see the same image.
inline HmdProfile camera_test_hmd(uint32_t size) { return small_hmd(size, size, kCameraTestFov, kCameraTestFov, 0.0f); }

// Pixels per tangent unit along x of that eye (the image spans tan(−0.5) … tan(0.5)).
inline double pixels_per_tangent(uint32_t size) { return size / (2.0 * std::tan(0.5)); }

// The step plane at distance `z` (both halves 6 × 6 m: they fill the view from 0.1 m on),
// its edge at x = `edge_x`; returns the indices of its two instances (left, right).
inline void add_step_plane(Scene& scene, float z, float edge_x = 0.0f) {
    add_emissive_square(scene, {edge_x - 3.0f, 0.0f, -z}, 6.0f, glm::vec3(kStepBright));
    add_emissive_square(scene, {edge_x + 3.0f, 0.0f, -z}, 6.0f, glm::vec3(kStepDim));
}

// The green channel along x, averaged over the rows `rows` around the middle of one eye.
inline std::vector<double> row_profile(const StereoImages& images, uint32_t eye, uint32_t rows = 8) {
    const uint32_t w = images.hdr_width, h = images.hdr_height;
    std::vector<double> profile(w, 0.0);
    for (uint32_t y = h / 2 - rows / 2; y < h / 2 + rows / 2; ++y)
        for (uint32_t x = 0; x < w; ++x) profile[x] += images.hdr[eye][(size_t(y) * w + x) * 4 + 1] / rows;
    return profile;
}

// Where the profile falls through `level` (linear interpolation between pixel centres,
// x = i + 0.5), scanning left to right; NaN if it never does.
inline double crossing(const std::vector<double>& profile, double level) {
    for (size_t i = 0; i + 1 < profile.size(); ++i)
        if (profile[i] >= level && profile[i + 1] < level)
            return i + 0.5 + (profile[i] - level) / (profile[i] - profile[i + 1]);
    return std::nan("");
}

// Width between the 25 % and 75 % points of the step: 2 · 0.6745 σ for a Gaussian blur.
inline double quartile_width(const std::vector<double>& profile) {
    const double lo = kStepDim, span = kStepBright - kStepDim;
    return crossing(profile, lo + 0.25 * span) - crossing(profile, lo + 0.75 * span);
}

inline bool all_finite_nonnegative(const std::vector<float>& rgba) {
    for (float v : rgba)
        if (!std::isfinite(v) || v < 0.0f) return false;
    return true;
}

}  // namespace parallax::testing
