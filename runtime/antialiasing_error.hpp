#pragma once
// What `parallax tradeoff --knob antialiasing` measures beyond the image error
// (docs/rendering.md, "Anti-aliasing: the trade, measured"). It compares display images —
// the sRGB-encoded eye images the lens pass reads, after the post filter — because that is
// where every anti-aliasing option has acted (FXAA runs on the display image), decoded to
// display-linear RGB so that an average of samples is an average of light.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace parallax {

// The reference renders kSupersample × kSupersample samples per test pixel (16 spp): at
// kSupersample times the render scale, averaged back in display-linear RGB — the resolve of
// the tone-mapped signal, which is what the eye integrates over a pixel.
inline constexpr uint32_t kSupersample = 4;
// A pixel is on a silhouette when the distances inside its footprint differ by more than
// this factor (10 %): a depth edge, not the slope of one surface.
inline constexpr double kSilhouetteDistanceStep = 0.1;
// A pixel "should change little" from one frame of the slow turn to the next when the
// reference's luminance there changes by less than this (display-linear, display white 1):
// about one 8-bit step in the mid-tones.
inline constexpr double kStillLuminanceChange = 0.005;

// RGBA8 sRGB → linear RGBA floats (alpha linear, as stored): every tradeoff knob that
// compares display-encoded images (panel or display) decodes with it.
std::vector<float> decode_srgb(std::span<const uint8_t> rgba8);

// factor × factor box average of a linear RGBA image; width and height must be multiples
// of factor (std::invalid_argument otherwise).
std::vector<float> box_downsample(std::span<const float> rgba, uint32_t width, uint32_t height, uint32_t factor);

// One weight per pixel of the (width / factor) × (height / factor) image: 1 where the
// footprint of the pixel in the supersampled reverse-Z depth image (its factor × factor
// block, with the next row and column so an edge on a block boundary counts) spans a
// distance step above kSilhouetteDistanceStep, else 0. Sky (depth 0) is infinitely far.
std::vector<float> silhouette_mask(std::span<const float> depth, uint32_t width, uint32_t height, uint32_t factor);

// Temporal shimmer over a slow head turn: the RMS over R, G, B of a test image's
// frame-to-frame change at the pixels where the reference barely changes
// (kStillLuminanceChange) — stairs that crawl and highlights that sparkle while the image
// should hold still. Frames are linear RGBA of one size.
class ShimmerAccumulator {
public:
    void add(std::span<const float> reference_before, std::span<const float> reference_after,
             std::span<const float> test_before, std::span<const float> test_after);
    double rms() const;            // 0 before any still pixel
    size_t still_pixels() const;   // summed over the frame pairs
    size_t pixels() const;         // every pixel of every pair

private:
    double squared_sum_ = 0.0;
    size_t still_ = 0;
    size_t pixels_ = 0;
};

}  // namespace parallax
