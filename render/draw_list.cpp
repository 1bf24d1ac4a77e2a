#include "render/draw_list.hpp"

#include <algorithm>

namespace parallax {

DrawList build_draw_list(const Scene& scene, const Frustum& frustum, const glm::vec3& viewer) {
    DrawList list;
    std::vector<std::pair<float, DrawItem>> blended;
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
        DrawItem item{i, m.double_sided};
        if (m.alpha_mode == AlphaMode::Blend) {
            glm::vec3 centre = glm::vec3(inst.world * glm::vec4(0.5f * (prim.bounds_min + prim.bounds_max), 1.0f));
            blended.emplace_back(glm::dot(centre - viewer, centre - viewer), item);
        } else {
            list.opaque.push_back(item);
        }
    }
    std::stable_sort(blended.begin(), blended.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& [distance, item] : blended) list.blended.push_back(item);
    return list;
}

}  // namespace parallax
