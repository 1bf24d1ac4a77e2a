#pragma once
// The scene file's "foveation" block (docs/formats.md, docs/rendering.md "Foveated
// rendering"): fixed foveated rendering by an inset. The whole field is rendered at
// `periphery_scale` of the eye resolution, a centred inset covering `inset` of the field's
// tangent extent (per axis) at the full resolution, and the lens-mesh pass joins them with
// a linear blend over the inset's outer `blend` (fraction of its extent per axis).
namespace parallax {

struct Foveation {
    float inset = 0.5f;            // (0, 1]: the inset's share of the field's tangent extent, per axis
    float periphery_scale = 0.5f;  // (0, 1]: the whole field's resolution, of the eye resolution
    float blend = 0.1f;            // [0, 0.5]: the seam's band, fraction of the inset's extent, per axis
};

// Bounds the scene file and the tradeoff ladder check against.
constexpr double kMinFoveationInset = 0.05, kMaxFoveationInset = 1.0;
constexpr double kMinPeripheryScale = 0.05, kMaxPeripheryScale = 1.0;
constexpr double kMaxFoveationBlend = 0.5;

}  // namespace parallax
