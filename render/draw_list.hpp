#pragma once
// The draws of one frame: instances that survive culling against the frustum that
// encloses both eyes, opaque and masked first, blended ones back to front.
#include <vector>

#include "render/scene/scene.hpp"
#include "render/stereo_views.hpp"

namespace parallax {

struct DrawItem {
    int instance = 0;
    bool double_sided = false;
};

struct DrawList {
    std::vector<DrawItem> opaque;   // OPAQUE and MASK
    std::vector<DrawItem> blended;  // BLEND, farthest first
    uint32_t culled = 0;
};

DrawList build_draw_list(const Scene& scene, const Frustum& frustum, const glm::vec3& viewer);

}  // namespace parallax
