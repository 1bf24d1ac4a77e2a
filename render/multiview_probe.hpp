#pragma once
// Multiview is the preferred stereo path, but a driver must get it right: Mesa 22.3's
// lavapipe (Debian 12) shades view 1 wrongly once a pass draws more than a trivial
// amount (docs/rendering.md has the evidence). The probe renders a small lit, distorted
// scene in both modes and compares; `auto` picks multiview only when the device agrees
// with the two-pass fallback within 1/255.
#include <string>

#include "render/graph/render_graph.hpp"

namespace parallax {

namespace vk {
class VulkanContext;
}

struct MultiviewProbe {
    bool multiview_correct = false;
    float max_difference = 0.0f;  // HDR, largest channel difference between the modes
};

MultiviewProbe probe_multiview(vk::VulkanContext& ctx);

enum class StereoChoice { Auto, Multiview, TwoPass };
StereoChoice parse_stereo_choice(const std::string& text);  // "auto", "multiview", "two-pass"

struct StereoDecision {
    StereoMode mode = StereoMode::Multiview;
    std::string reason;
    MultiviewProbe probe;
    bool probed = false;
};
StereoDecision decide_stereo_mode(vk::VulkanContext& ctx, StereoChoice choice);

}  // namespace parallax
