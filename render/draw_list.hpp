#pragma once
// The draws of one frame: instances that survive culling against the frustum that
// encloses both eyes, opaque and masked first, blended ones back to front, each with its
// shading rate (per vertex when its material asks, or when all of it is farther than the
// governor's per-vertex distance).
#include <limits>
#include <vector>

#include "render/scene/scene.hpp"
#include "render/stereo_views.hpp"

namespace parallax {

struct DrawItem {
    int instance = 0;
    bool double_sided = false;
    bool per_vertex = false;  // Gouraud: lit per vertex (docs/rendering.md, "Shading models")
};

struct DrawList {
    std::vector<DrawItem> opaque;   // OPAQUE and MASK
    std::vector<DrawItem> blended;  // BLEND, farthest first
    uint32_t culled = 0;
};

// Opaque draws nearest first (by the centre of their bounds), so that the depth test
// rejects what they hide before it is shaded; or in scene order (only to measure that).
enum class OpaqueOrder { FrontToBack, Scene };

// `per_vertex_beyond`: instances whose world bounds lie entirely at least this far from
// the viewer are shaded per vertex whatever their material says; 0 means every instance,
// including one whose bounds hold the viewer (distance 0).
DrawList build_draw_list(const Scene& scene, const Frustum& frustum, const glm::vec3& viewer,
                         float per_vertex_beyond = std::numeric_limits<float>::infinity(),
                         OpaqueOrder order = OpaqueOrder::FrontToBack);

// The draws of `draws` whose instance bounds intersect `frustum`, in the same order with
// the same shading rates (a sub-frustum's pass, e.g. a foveated frame's inset, draws the
// same pixels as the whole list would); `culled` adds the instances it drops.
DrawList cull_draw_list(const DrawList& draws, const Scene& scene, const Frustum& frustum);

// Distance from `point` to the world-space box around an instance's local bounds (0 inside).
float distance_to_bounds(const glm::mat4& world, const glm::vec3& bounds_min, const glm::vec3& bounds_max,
                         const glm::vec3& point);

}  // namespace parallax
