#pragma once
// The world-space box around every instance of a scene (framing the default head pose,
// fitting the spot-light shadow map's depth range).
#include <glm/glm.hpp>

#include "render/scene/scene.hpp"

namespace parallax {

// False for a scene without instances (or with non-finite bounds): lo/hi are then unusable.
bool scene_bounds(const Scene& scene, glm::vec3& lo, glm::vec3& hi);

}  // namespace parallax
