#include "render/scene/scene_bounds.hpp"

#include <cmath>

namespace parallax {

bool scene_bounds(const Scene& scene, glm::vec3& lo, glm::vec3& hi) {
    lo = glm::vec3(INFINITY);
    hi = glm::vec3(-INFINITY);
    for (const Instance& inst : scene.instances) {
        const Primitive& p = scene.primitives[inst.primitive];
        for (int i = 0; i < 8; ++i) {
            glm::vec3 c((i & 1) ? p.bounds_max.x : p.bounds_min.x, (i & 2) ? p.bounds_max.y : p.bounds_min.y,
                        (i & 4) ? p.bounds_max.z : p.bounds_min.z);
            glm::vec3 w = glm::vec3(inst.world * glm::vec4(c, 1.0f));
            lo = glm::min(lo, w);
            hi = glm::max(hi, w);
        }
    }
    return !scene.instances.empty() && std::isfinite(lo.x) && std::isfinite(hi.x);
}

}  // namespace parallax
