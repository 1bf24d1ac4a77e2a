#pragma once
// Shared by the shadow render tests (cascades, spot light): the scene's material and head
// pose, and the CPU ray casts that predict which plane pixels are shadowed.
#include <array>
#include <functional>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "render/scene/scene.hpp"
#include "render/stereo_views.hpp"
#include "tracking/pose.hpp"

namespace parallax::testing {

// An axis-aligned box for the CPU ray casts.
struct Box {
    glm::vec3 centre, size;
};
// Slab test: the entry distance when the ray o + t·d meets the box grown by `grow` at t > 0.
std::optional<float> hit_box(const glm::vec3& o, const glm::vec3& d, const Box& b, float grow);

// Rough white dielectric: diffuse only, so a shadowed pixel without environment is black.
Material matte_white();

// Standing at 1.6 m, looking 30° down.
Pose looking_down();

// The unit world direction through the centre of pixel (col, row) of a size×size eye image.
glm::vec3 pixel_ray(const EyeView& eye, uint32_t col, uint32_t row, uint32_t size);

// The pixel of a size×size eye image that a world point falls in, if it is in the image.
std::optional<glm::uvec2> pixel_of(const EyeView& eye, const glm::vec3& world, uint32_t size);

enum class Predicted { Skip, Lit, Shadowed };

// A plane pixel the CPU judged: certainly lit, certainly shadowed, or not judged (near a
// predicted edge, hidden, off the plane).
struct PlanePixel {
    Predicted predicted = Predicted::Skip;
    glm::vec3 world{0.0f};
    float view_depth = 0.0f;
};
using Classifier = std::function<PlanePixel(const EyeView& eye, uint32_t col, uint32_t row)>;

// (left, right) pixel pairs of the plane points that both eyes predict as shadowed.
std::vector<std::array<glm::uvec2, 2>> shadowed_in_both_eyes(const std::array<EyeView, 2>& eyes, uint32_t size,
                                                             const Classifier& classify);

}  // namespace parallax::testing
