#pragma once
// Rotation helpers shared by fusion, prediction and trace handling. Everything works on
// unit Hamilton quaternions in double precision; rotation vectors are axis * angle (rad).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace parallax {

// exp map: the unit quaternion rotating by |v| radians about v/|v|.
glm::dquat quat_exp(const glm::dvec3& rotation_vector);

// log map: the rotation vector of q, taken on the shorter arc (|angle| <= pi).
glm::dvec3 quat_log(const glm::dquat& q);

// q scaled back to unit length. Prediction and integration call this after every step so
// that rounding never accumulates into a non-rotation.
glm::dquat renormalized(const glm::dquat& q);

// q or -q, whichever lies in the same hemisphere as reference (dot >= 0).
glm::dquat same_hemisphere(const glm::dquat& q, const glm::dquat& reference);

// Angle in radians of the rotation taking a to b (0..pi), robust for tiny angles.
double rotation_angle_between(const glm::dquat& a, const glm::dquat& b);

// Shortest-arc spherical interpolation; t = 0 gives a, t = 1 gives b.
glm::dquat slerp_shortest(const glm::dquat& a, const glm::dquat& b, double t);

}  // namespace parallax
