#include "render/stereo_views.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

namespace parallax {

glm::mat4 reverse_z_projection(const EyeFov& fov, float near) {
    const float l = std::tan(fov.angle_left), r = std::tan(fov.angle_right);
    const float u = std::tan(fov.angle_up), d = std::tan(fov.angle_down);
    // Clip from eye (x, y, z): x_c = (2x + (r+l) z)/(r-l), y_c = (-2y - (u+d) z)/(u-d),
    // z_c = near, w_c = -z. So x_ndc = -1 at tan = l, y_ndc = -1 (top row) at tan = u.
    glm::mat4 m(0.0f);  // column-major: m[col][row]
    m[0][0] = 2.0f / (r - l);
    m[2][0] = (r + l) / (r - l);
    m[1][1] = -2.0f / (u - d);
    m[2][1] = -(u + d) / (u - d);
    m[3][2] = near;
    m[2][3] = -1.0f;
    return m;
}

std::array<EyeView, 2> eye_views(const HmdProfile& hmd, const Pose& head, float near) {
    const glm::quat orientation = glm::quat(head.orientation);
    const glm::vec3 position = glm::vec3(head.position);
    std::array<EyeView, 2> eyes;
    for (int i = 0; i < 2; ++i) {
        const float side = i == 0 ? -0.5f : 0.5f;
        EyeView& eye = eyes[i];
        eye.position = position + orientation * glm::vec3(side * hmd.ipd_m, 0.0f, 0.0f);
        glm::mat4 eye_to_world = glm::translate(glm::mat4(1.0f), eye.position) * glm::mat4_cast(orientation);
        eye.view = glm::inverse(eye_to_world);
        eye.fov = hmd.fov[i];
        eye.projection = reverse_z_projection(hmd.fov[i], near);
    }
    return eyes;
}

namespace {

glm::vec4 plane_through(const glm::vec3& point, const glm::vec3& inward_normal) {
    glm::vec3 n = glm::normalize(inward_normal);
    return glm::vec4(n, -glm::dot(n, point));
}

}  // namespace

Frustum stereo_cull_frustum(const std::array<EyeView, 2>& eyes, const Pose& head, float near) {
    const glm::quat q = glm::quat(head.orientation);
    const glm::vec3 right = q * glm::vec3(1, 0, 0), up = q * glm::vec3(0, 1, 0), fwd = q * glm::vec3(0, 0, -1);
    const float tl = std::min(std::tan(eyes[0].fov.angle_left), std::tan(eyes[1].fov.angle_left));
    const float tr = std::max(std::tan(eyes[0].fov.angle_right), std::tan(eyes[1].fov.angle_right));
    const float tu = std::max(std::tan(eyes[0].fov.angle_up), std::tan(eyes[1].fov.angle_up));
    const float td = std::min(std::tan(eyes[0].fov.angle_down), std::tan(eyes[1].fov.angle_down));
    const glm::vec3 centre = 0.5f * (eyes[0].position + eyes[1].position);
    Frustum f;
    // Side plane through an eye containing the boundary ray fwd + t*right: normal ⟂ both that ray and up.
    f.planes[0] = plane_through(eyes[0].position, glm::cross(up, fwd + tl * right) * -1.0f);
    f.planes[1] = plane_through(eyes[1].position, glm::cross(up, fwd + tr * right));
    f.planes[2] = plane_through(centre, glm::cross(right, fwd + td * up));
    f.planes[3] = plane_through(centre, glm::cross(right, fwd + tu * up) * -1.0f);
    f.planes[4] = plane_through(centre + near * fwd, fwd);
    return f;
}

std::array<glm::vec3, 8> world_box_corners(const glm::mat4& world, const glm::vec3& lo, const glm::vec3& hi) {
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        glm::vec3 local((i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z);
        corners[i] = glm::vec3(world * glm::vec4(local, 1.0f));
    }
    return corners;
}

bool intersects(const Frustum& frustum, const glm::mat4& world, const glm::vec3& lo, const glm::vec3& hi) {
    const std::array<glm::vec3, 8> corners = world_box_corners(world, lo, hi);
    for (const glm::vec4& plane : frustum.planes) {
        bool all_outside = true;
        for (const glm::vec3& c : corners)
            if (glm::dot(glm::vec3(plane), c) + plane.w >= 0.0f) {
                all_outside = false;
                break;
            }
        if (all_outside) return false;
    }
    return true;
}

}  // namespace parallax
