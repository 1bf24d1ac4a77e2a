#pragma once
// Do the two eyes agree where they see the same surface? Issue 12 asks it of the
// interleaved effects: each eye's block pattern lands on other screen positions, so the
// two eyes' errors differ, and a difference between the eyes is what a headset user sees
// as shimmer in depth (binocular rivalry), however small each eye's error. Every left-eye
// pixel with geometry is unprojected with its depth, projected into the right eye, and
// kept when the right eye's depth there agrees (both eyes see that surface, not an
// occluder); the two HDR values are then compared. View-dependent shading (specular, the
// shafts' path lengths) and the nearest-pixel resampling differ between the eyes too, so a
// setting's difference is read against its reference's, measured the same way.
#include <array>
#include <cstddef>
#include <vector>

#include "render/stereo_views.hpp"

namespace parallax {

struct InterEyeDifference {
    double rmse = 0.0;     // over R, G, B of the matched pixels
    size_t matched = 0;    // left pixels whose surface the right eye sees
    size_t geometry = 0;   // left pixels with geometry (depth > 0)
};

// `hdr`: per eye RGBA floats, `depth`: per eye reverse-Z (0 far), both width × height,
// rows top to bottom, rendered for `eyes`. `depth_tolerance`: the relative depth agreement
// that counts as the same surface. Throws std::invalid_argument on sizes that do not match.
InterEyeDifference inter_eye_difference(const std::array<std::vector<float>, 2>& hdr,
                                        const std::array<std::vector<float>, 2>& depth, uint32_t width,
                                        uint32_t height, const std::array<EyeView, 2>& eyes,
                                        double depth_tolerance = 0.01);

}  // namespace parallax
