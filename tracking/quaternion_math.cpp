#include "tracking/quaternion_math.hpp"

#include <cmath>

namespace parallax {

glm::dquat quat_exp(const glm::dvec3& v) {
    const double angle = glm::length(v);
    // sin(x/2)/x by its Taylor series near 0: the direct quotient loses all precision.
    const double half_sinc = angle < 1e-6 ? 0.5 - angle * angle / 48.0 : std::sin(angle * 0.5) / angle;
    return renormalized(glm::dquat(std::cos(angle * 0.5), v.x * half_sinc, v.y * half_sinc, v.z * half_sinc));
}

glm::dvec3 quat_log(const glm::dquat& q_in) {
    const glm::dquat q = q_in.w < 0.0 ? -q_in : q_in;
    const glm::dvec3 im(q.x, q.y, q.z);
    const double s = glm::length(im);
    if (s < 1e-12) return 2.0 * im;  // angle ~ 2s, axis im/s
    // atan2 keeps full precision at both small and near-pi angles, unlike acos(w).
    return im * (2.0 * std::atan2(s, q.w) / s);
}

glm::dquat renormalized(const glm::dquat& q) {
    const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
    if (!(n > 0.0) || !std::isfinite(n)) return glm::dquat(1.0, 0.0, 0.0, 0.0);
    return glm::dquat(q.w / n, q.x / n, q.y / n, q.z / n);
}

glm::dquat same_hemisphere(const glm::dquat& q, const glm::dquat& reference) {
    return glm::dot(q, reference) < 0.0 ? -q : q;
}

double rotation_angle_between(const glm::dquat& a, const glm::dquat& b) {
    const glm::dquat d = glm::conjugate(a) * b;
    const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
    return 2.0 * std::atan2(s, std::abs(d.w));
}

glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double t) {
    const glm::dquat delta = glm::conjugate(a) * same_hemisphere(b, a);
    return renormalized(a * quat_exp(quat_log(delta) * t));
}

}  // namespace parallax
