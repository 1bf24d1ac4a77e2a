#pragma once
// The scene's participating medium (docs/formats.md "medium"; section 4.5 of the
// algorithms digest): homogeneous, single scattering of the first shadow-casting
// directional light (the sun). Absent: clear air, and no light-shaft passes.
namespace parallax {

struct Medium {
    float sigma_t = 0.05f;  // extinction coefficient, 1/m
    float sigma_s = 0.04f;  // scattering coefficient, 1/m (≤ sigma_t: albedo at most 1)
    float g = 0.0f;         // Henyey–Greenstein asymmetry, 0: isotropic
    float far_m = 100.0f;   // where the medium ends: the sky's distance, and the farthest any march goes
};

}  // namespace parallax
