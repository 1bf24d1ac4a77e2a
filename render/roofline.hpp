#pragma once
// `parallax bench --roofline`: what this device can do for the frame's own work, measured
// in the same run as the bench. Probes: a trivial fullscreen pass, fullscreen passes with
// k = 1, 3, 8 bilinear fetches per pixel from an RGBA8 and an RGBA16F source (a line fitted
// through them gives the cost of one fetch per pixel), and the frame's visible triangles
// depth-only — each at the frame's sizes, both eyes by multiview. From those, each pass's
// bound (docs/rendering.md "Roofline"): the cheapest pass that does the same pixels,
// fetches and triangles, and the pass's ratio to it.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <vulkan/vulkan.h>

namespace parallax {

namespace vk {
class VulkanContext;
}

// Bilinear fetches per pixel, by texel size: 4-byte texels (RGBA8, sRGB, R11G11B10,
// E5B9G9R9, D32) cost like RGBA8, 8-byte ones (RGBA16F) like RGBA16F. A trilinear fetch
// counts two.
struct FetchMix {
    uint32_t rgba8 = 0;
    uint32_t rgba16f = 0;
    uint32_t total() const { return rgba8 + rgba16f; }
};
enum class TexelClass { Rgba8, Rgba16f };
TexelClass texel_class(VkFormat format);
void add_fetches(FetchMix& mix, VkFormat format, uint32_t bilinear_fetches);

// One source format's fullscreen cost against fetches per pixel, and its least-squares line.
struct FetchLine {
    std::map<uint32_t, double> measured_ms;  // k -> median ms (k = 0: the trivial pass)
    double fixed_ms = 0.0;                   // the line at k = 0
    double per_fetch_ms = 0.0;               // slope: one more fetch per pixel, both eyes
};

// The fullscreen probes at one size (both eyes).
struct FullscreenCosts {
    VkExtent2D extent{};
    VkFormat target = VK_FORMAT_UNDEFINED;
    double trivial_ms = 0.0;
    FetchLine rgba8, rgba16f;
    // trivial + the fitted cost of each fetch: the bound of a pass with `mix` per pixel.
    double bound_ms(const FetchMix& mix) const;
};

// World-space triangles (three positions each), what the frame draws.
struct Triangles {
    std::vector<glm::vec3> positions;
    uint32_t count() const { return static_cast<uint32_t>(positions.size() / 3); }
};

struct DepthOnlyCost {
    VkExtent2D extent{};
    uint32_t triangles = 0;  // per eye
    double ms = 0.0;         // both eyes
};

// A pass's bound and what it was built from.
struct PassBound {
    std::string construction;  // in words, e.g. "triangles depth-only + fullscreen, 4 RGBA16F fetches"
    double bound_ms = 0.0;
};

class Roofline {
public:
    // `repeats`: timed submits per probe (after one warm-up); each probe's fastest counts.
    Roofline(vk::VulkanContext& ctx, uint32_t repeats);

    // The trivial pass and k = 1, 3, 8 fetches from each source format, into a `target`
    // image of `extent` (2 layers, multiview).
    FullscreenCosts measure_fullscreen(VkExtent2D extent, VkFormat target);
    // The triangles into a D32 reverse-Z depth image of `extent` per eye, one draw,
    // back faces culled (double-sided triangles come in both windings).
    DepthOnlyCost measure_depth_only(const Triangles& triangles, const std::array<glm::mat4, 2>& view_projection,
                                     VkExtent2D extent);

private:
    double fullscreen_ms(VkExtent2D extent, VkFormat target, VkFormat source, uint32_t fetches);

    vk::VulkanContext& ctx_;
    uint32_t repeats_;
};

FetchLine fit_line(std::map<uint32_t, double> measured_ms);

// What one pass of the frame does per pixel, so that the roofline can build its bound.
struct PassWork {
    std::string pass;
    VkExtent2D extent{};  // both eyes, this size each
    VkFormat target = VK_FORMAT_UNDEFINED;
    FetchMix fetches;     // bilinear fetches per pixel
    bool triangles = false;  // draws the frame's triangles (their depth-only cost adds)
};

// The frame's work from the renderer (StereoRenderer::roofline_work).
struct RooflineWork {
    VkExtent2D render{};  // eye passes, per eye
    Triangles triangles;  // visible, world space
    std::array<glm::mat4, 2> view_projection{};
    std::vector<PassWork> passes;  // the passes that have a bound construction
};

struct RooflineResult {
    // One fullscreen probe set per (size, target format) the passes use, in that order.
    std::vector<FullscreenCosts> fullscreen;
    DepthOnlyCost depth_only;
    std::map<std::string, PassBound> bounds;  // by pass
};

// Measures every probe `work` needs, then each pass's bound.
RooflineResult measure_roofline(vk::VulkanContext& ctx, const RooflineWork& work, uint32_t repeats);

}  // namespace parallax
