#pragma once
// Eye poses and projections from a head pose and a headset profile (OpenXR conventions,
// docs/formats.md), and the single culling frustum that encloses both eyes.
#include <array>

#include <glm/glm.hpp>

#include "render/hmd/hmd_profile.hpp"
#include "tracking/pose.hpp"

namespace parallax {

// Default near plane: 1 cm. The far plane is at infinity (reverse-Z, float depth).
constexpr float kNearPlane = 0.01f;

struct EyeView {
    glm::mat4 view{1.0f};        // world -> eye
    glm::mat4 projection{1.0f};  // eye -> Vulkan clip, reverse-Z, infinite far
    glm::vec3 position{0.0f};    // world
    EyeFov fov;
};

// Reverse-Z infinite projection for an asymmetric OpenXR fov: depth 1 at `near`, 0 at
// infinity; row 0 of the image is the top (angle_up).
glm::mat4 reverse_z_projection(const EyeFov& fov, float near);

std::array<EyeView, 2> eye_views(const HmdProfile& hmd, const Pose& head, float near = kNearPlane);

// Planes (xyz normal pointing inward, w offset): inside when dot(n, p) + w >= 0.
struct Frustum {
    std::array<glm::vec4, 5> planes{};  // left, right, bottom, top, near; no far plane
};

// One convex volume that contains both eye frusta: the outer side planes of the two
// eyes, the widest top and bottom, the nearer near plane.
Frustum stereo_cull_frustum(const std::array<EyeView, 2>& eyes, const Pose& head, float near = kNearPlane);

// The 8 world-space corners of a local box under `world`.
std::array<glm::vec3, 8> world_box_corners(const glm::mat4& world, const glm::vec3& lo, const glm::vec3& hi);

// Conservative: false only when the world-space box is fully outside one plane.
bool intersects(const Frustum& frustum, const glm::mat4& world, const glm::vec3& local_min,
                const glm::vec3& local_max);

}  // namespace parallax
