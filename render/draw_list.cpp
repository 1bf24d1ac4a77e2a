#include "render/draw_list.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {

float distance_to_bounds(const glm::mat4& world, const glm::vec3& bounds_min, const glm::vec3& bounds_max,
                         const glm::vec3& point) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(std::numeric_limits<float>::lowest());
    for (const glm::vec3& w : world_box_corners(world, bounds_min, bounds_max)) {
        lo = glm::min(lo, w);
        hi = glm::max(hi, w);
    }
    return glm::length(point - glm::clamp(point, lo, hi));
}

DrawList build_draw_list(const Scene& scene, const Frustum& frustum, const glm::vec3& viewer,
                         float per_vertex_beyond, OpaqueOrder order) {
    DrawList list;
    std::vector<std::pair<float, DrawItem>> blended, opaque;
    for (int i = 0; i < static_cast<int>(scene.instances.size()); ++i) {
        const Instance& inst = scene.instances[i];
        const Primitive& prim = scene.primitives[inst.primitive];
        if (prim.index_count == 0) continue;
        if (!intersects(frustum, inst.world, prim.bounds_min, prim.bounds_max)) {
            ++list.culled;
            continue;
        }
        const bool has_material = prim.material >= 0 && prim.material < static_cast<int>(scene.materials.size());
        const Material fallback;
        const Material& m = has_material ? scene.materials[prim.material] : fallback;
        const bool far = std::isfinite(per_vertex_beyond) &&
                         distance_to_bounds(inst.world, prim.bounds_min, prim.bounds_max, viewer) >= per_vertex_beyond;
        DrawItem item{i, m.double_sided, m.rate == ShadingRate::PerVertex || far};
        const glm::vec3 centre = glm::vec3(inst.world * glm::vec4(0.5f * (prim.bounds_min + prim.bounds_max), 1.0f));
        const float distance2 = glm::dot(centre - viewer, centre - viewer);
        (m.alpha_mode == AlphaMode::Blend ? blended : opaque).emplace_back(distance2, item);
    }
    std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    if (order == OpaqueOrder::FrontToBack)
        std::stable_sort(opaque.begin(), opaque.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [distance, item] : opaque) list.opaque.push_back(item);
    for (const auto& [distance, item] : blended) list.blended.push_back(item);
    return list;
}

DrawList cull_draw_list(const DrawList& draws, const Scene& scene, const Frustum& frustum) {
    DrawList list;
    list.culled = draws.culled;
    const auto keep = [&](const std::vector<DrawItem>& from, std::vector<DrawItem>& to) {
        for (const DrawItem& item : from) {
            const Instance& inst = scene.instances[item.instance];
            const Primitive& prim = scene.primitives[inst.primitive];
            if (intersects(frustum, inst.world, prim.bounds_min, prim.bounds_max)) {
                to.push_back(item);
            } else {
                ++list.culled;
            }
        }
    };
    keep(draws.opaque, list.opaque);
    keep(draws.blended, list.blended);
    return list;
}

}  // namespace parallax
