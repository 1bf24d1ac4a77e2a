#pragma once
// The scene file's "effects" block (docs/formats.md): what post-processing a scene asks
// for. An absent effect is std::nullopt and costs nothing (its passes are not added).
// Defaults are the issue's; sizes are in degrees of visual angle or metres, never pixels.
#include <array>
#include <optional>

namespace parallax {

// Section 4.1 of the algorithms digest: global tone mapping with time-averaged adaptation.
struct TonemapEffect {
    float key = 0.18f;           // α: the relative luminance the metered average maps to
    float white = 4.0f;          // Y_w: relative luminance mapped to display white
    float center_weight = 0.0f;  // 0: meter the whole image; 1: only the gaze area
    struct Adaptation {
        float dark_to_bright_s = 0.1f;  // τ when the scene gets brighter (the eye is faster)
        float bright_to_dark_s = 0.8f;  // τ when it gets darker
    } adaptation;
    // Percentile clipping of the metered luminance (histogram metering): the darkest
    // `low` % and brightest (100 − `high`) % of the metered area are left out. Off by default.
    std::optional<std::array<float, 2>> clip_percentiles;
};

struct BloomEffect {
    float threshold = 1.5f;  // relative luminance (4.1's Y_r) above which pixels glow
    float sigma_deg = 0.8f;  // Gaussian spread, degrees of visual angle
    int taps = 9;
    bool importance_sampled = true;
    float strength = 1.0f;
};

struct FlareEffect {
    float intensity = 1.0f;
};

struct DofEffect {
    bool focus_auto = false;  // "focus_m": "auto": the vergence distance of the eyes' centre rays
    float focus_m = 2.0f;
    float aperture_m = 0.004f;
    int samples = 16;
};

struct MotionBlurEffect {
    float exposure_s = 0.008f;
    int samples = 8;
    bool head_motion = false;  // blur from head rotation too (off: timewarp and comfort)
};

// Light shafts (section 4.5 of the algorithms digest; render/passes/shafts_pass.hpp): the
// march through the scene's medium. They run whenever the scene has a medium; this block
// only tunes them (and is an error without one).
enum class ShaftsPattern {
    Interleaved,  // M×M blocks, each pixel a different N/M² subset, then the block sum
    Independent,  // N/M² jittered offsets per pixel, random per pixel (noise)
    Identical,    // the same N/M² offsets in every pixel (banding)
};
struct ShaftsEffect {
    int samples = 64;  // N: the march's samples of the full estimate
    int block = 4;     // M
    ShaftsPattern pattern = ShaftsPattern::Interleaved;
    int divisor = 1;   // the march's resolution: 1, 2 or 4 (scale 1, ½, ¼ per axis)
};

// Ambient obscurance and indirect light (section 4.6 of the algorithms digest;
// render/passes/ao_pass.hpp): only with this block does the frame get the depth prepass
// and the obscurance passes. The sampling knobs are the light shafts' (pattern, M, scale).
enum class AoIndirect {
    None,      // the ambient term times the accessibility only
    Cheap,     // + the digest's I ≈ L_r·(1 − O): no colour bleeding
    Bleeding,  // + the previous frame's colour where the test says occluded
};
enum class AoMethod {
    Containment,  // random points in the sphere of radius R, behind the depth buffer?
    Raymarch,     // coarse steps + binary search along each direction (the reference)
};
struct AoEffect {
    float radius_m = 0.5f;  // R
    float alpha = 1.0f;     // μ(d) = (d/R)^α
    int samples = 16;       // N
    int block = 4;          // M
    ShaftsPattern pattern = ShaftsPattern::Interleaved;
    int divisor = 1;        // 1, 2 or 4 (scale 1, ½, ¼ per axis)
    AoIndirect indirect = AoIndirect::None;
    AoMethod method = AoMethod::Containment;
};

struct Effects {
    std::optional<TonemapEffect> tonemap;
    std::optional<BloomEffect> bloom;
    std::optional<FlareEffect> flare;
    std::optional<DofEffect> dof;
    std::optional<MotionBlurEffect> motion_blur;
    std::optional<ShaftsEffect> shafts;
    std::optional<AoEffect> ao;
};

}  // namespace parallax
