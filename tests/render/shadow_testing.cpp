#include "tests/render/shadow_testing.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

namespace parallax::testing {

std::optional<float> hit_box(const glm::vec3& o, const glm::vec3& d, const Box& b, float grow) {
    const glm::vec3 lo = b.centre - 0.5f * b.size - grow, hi = b.centre + 0.5f * b.size + grow;
    float t0 = 0.0f, t1 = 1e30f;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-9f) {
            if (o[a] < lo[a] || o[a] > hi[a]) return std::nullopt;
            continue;
        }
        float ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    if (t0 > t1) return std::nullopt;
    return t0;
}

Material matte_white() {
    Material white;
    white.base_color_factor = glm::vec4(0.8f, 0.8f, 0.8f, 1.0f);
    white.metallic_factor = 0.0f;
    white.roughness_factor = 1.0f;
    return white;
}

Pose looking_down() {
    Pose head;
    head.position = glm::dvec3(0.0, 1.6, 0.0);
    head.orientation = glm::angleAxis(-0.5236, glm::dvec3(1, 0, 0));  // 30° down
    return head;
}

glm::vec3 pixel_ray(const EyeView& eye, uint32_t col, uint32_t row, uint32_t size) {
    const glm::mat4 inverse = glm::inverse(eye.projection * eye.view);
    const glm::vec2 ndc((col + 0.5f) / size * 2.0f - 1.0f, (row + 0.5f) / size * 2.0f - 1.0f);
    const glm::vec4 far_point = inverse * glm::vec4(ndc, 0.5f, 1.0f);
    return glm::normalize(glm::vec3(far_point) / far_point.w - eye.position);
}

std::optional<glm::uvec2> pixel_of(const EyeView& eye, const glm::vec3& world, uint32_t size) {
    const glm::vec4 clip = eye.projection * eye.view * glm::vec4(world, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    const int col = int(std::floor((ndc.x * 0.5f + 0.5f) * size)), row = int(std::floor((ndc.y * 0.5f + 0.5f) * size));
    if (col < 0 || row < 0 || col >= int(size) || row >= int(size)) return std::nullopt;
    return glm::uvec2(col, row);
}

std::vector<std::array<glm::uvec2, 2>> shadowed_in_both_eyes(const std::array<EyeView, 2>& eyes, uint32_t size,
                                                             const Classifier& classify) {
    std::vector<std::array<glm::uvec2, 2>> pairs;
    for (uint32_t row = 0; row < size; ++row)
        for (uint32_t col = 0; col < size; ++col) {
            const PlanePixel left = classify(eyes[0], col, row);
            if (left.predicted != Predicted::Shadowed) continue;
            const auto right = pixel_of(eyes[1], left.world, size);
            if (right && classify(eyes[1], right->x, right->y).predicted == Predicted::Shadowed)
                pairs.push_back({glm::uvec2(col, row), *right});
        }
    return pairs;
}

}  // namespace parallax::testing
