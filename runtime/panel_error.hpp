#pragma once
// The error a user sees on the headset: both eyes' native panel images (RGBA8, sRGB) decoded
// to linear RGB and compared pixel by pixel (runtime/image_error.hpp). Render images of
// different sizes, foveated or not, all meet here, so every knob's error is in one space:
// `parallax tradeoff`'s resolution and foveation errors, the governor's curves
// (runtime/governor_curves.hpp) and a replay's quality error (runtime/replay_quality.hpp).
#include <array>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/image_error.hpp"

namespace parallax {

// Per eye, one weight per panel pixel; empty: every panel pixel once.
using PanelWeights = std::array<std::vector<float>, 2>;

// Throws std::invalid_argument when the panels differ in size.
ImageError panel_error(const StereoImages& reference, const StereoImages& test, const PanelWeights& weights = {});

}  // namespace parallax
