#include "render/shadow_cascades.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace parallax {

std::vector<float> cascade_splits(float near, float far, int count, float lambda) {
    count = std::clamp(count, 1, kMaxCascades);
    // Doubles: at a 1:10⁶ ratio the logarithmic term spans twelve decades of pow().
    const double n = std::max<double>(near, 1e-6), f = std::max<double>(far, n * (1.0 + 1e-6));
    const double l = std::clamp<double>(lambda, 0.0, 1.0);
    std::vector<float> splits(count + 1);
    for (int i = 0; i <= count; ++i) {
        const double t = double(i) / count;
        const double log_split = n * std::pow(f / n, t);
        const double uniform_split = n + (f - n) * t;
        splits[i] = float(l * log_split + (1.0 - l) * uniform_split);
    }
    splits.front() = float(n);  // exact ends: no gap before cascade 0 or after the last
    splits.back() = float(f);
    return splits;
}

std::array<glm::vec3, 8> frustum_slice_corners(const EyeView& eye, float near, float far) {
    const glm::mat4 eye_to_world = glm::inverse(eye.view);
    const float tl = std::tan(eye.fov.angle_left), tr = std::tan(eye.fov.angle_right);
    const float tu = std::tan(eye.fov.angle_up), td = std::tan(eye.fov.angle_down);
    std::array<glm::vec3, 8> corners;
    for (int i = 0; i < 8; ++i) {
        const float d = (i & 4) ? far : near;
        const glm::vec4 local(((i & 1) ? tr : tl) * d, ((i & 2) ? tu : td) * d, -d, 1.0f);
        corners[i] = glm::vec3(eye_to_world * local);
    }
    return corners;
}

glm::mat3 light_basis(const glm::vec3& light_direction) {
    const float len = glm::length(light_direction);
    const glm::vec3 forward = len > 1e-6f && std::isfinite(len) ? light_direction / len : glm::vec3(0, -1, 0);
    // Any fixed helper not parallel to the light: world up, or +X for a (near-)vertical light.
    const glm::vec3 helper = std::abs(forward.y) > 0.99f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 right = glm::normalize(glm::cross(forward, helper));
    const glm::vec3 up = glm::cross(right, forward);
    return glm::mat3(right, up, forward);
}

namespace {

// Rounds up to 1/64 of a power-of-two bracket: float noise in the corner distances as the
// head turns must not change the radius (and so the texel size) from frame to frame.
float quantise_radius(float r) {
    const float step = std::exp2(std::ceil(std::log2(std::max(r, 1e-6f)))) / 64.0f;
    return std::ceil(r / step) * step;
}

}  // namespace

Cascade fit_cascade(const std::array<EyeView, 2>& eyes, float split_near, float split_far,
                    const glm::vec3& light_direction, const CascadeSettings& settings) {
    std::array<glm::vec3, 16> corners;
    for (int e = 0; e < 2; ++e) {
        const auto slice = frustum_slice_corners(eyes[e], split_near, split_far);
        std::copy(slice.begin(), slice.end(), corners.begin() + 8 * e);
    }
    // The corners are rigid with the head, so centroid and max distance to it are too: the
    // sphere only moves with the head, its radius never changes (stable texel size).
    glm::dvec3 sum(0.0);
    for (const glm::vec3& c : corners) sum += glm::dvec3(c);
    const glm::vec3 centroid = glm::vec3(sum / 16.0);
    float radius = 0.0f;
    for (const glm::vec3& c : corners) radius = std::max(radius, glm::length(c - centroid));

    Cascade cascade;
    cascade.split_near = split_near;
    cascade.split_far = split_far;
    cascade.radius = quantise_radius(radius);
    const uint32_t resolution = std::max(1u, settings.resolution);
    cascade.texel = 2.0f * cascade.radius / float(resolution);

    // Snap the centre to whole texels of a grid fixed in light space: a moving head then
    // slides the map by whole texels, so the rasterised shadow edges do not crawl.
    const glm::mat3 basis = light_basis(light_direction);
    const glm::vec3 in_light = glm::transpose(basis) * centroid;
    cascade.origin_light = glm::floor(glm::vec2(in_light) / cascade.texel + 0.5f) * cascade.texel;
    cascade.centre = basis * glm::vec3(cascade.origin_light, in_light.z);

    const glm::vec3 forward = basis[2], up = basis[1];
    const float back = cascade.radius + std::max(0.0f, settings.caster_distance);
    const glm::vec3 eye = cascade.centre - forward * back;
    const glm::mat4 view = glm::lookAt(eye, cascade.centre, up);
    const float r = cascade.radius;
    const glm::mat4 projection = glm::orthoRH_ZO(-r, r, -r, r, 0.0f, back + r);
    cascade.view_projection = projection * view;
    return cascade;
}

std::vector<Cascade> fit_cascades(const std::array<EyeView, 2>& eyes, const glm::vec3& light_direction,
                                  const CascadeSettings& settings) {
    const std::vector<float> splits =
        cascade_splits(settings.near, settings.distance, settings.cascades, settings.lambda);
    std::vector<Cascade> cascades;
    const float band = std::clamp(settings.blend_band, 0.0f, 0.5f);
    for (size_t i = 0; i + 1 < splits.size(); ++i) {
        // Cover the previous cascade's blend band too, so a pixel in the band has both maps.
        const float fit_near = i == 0 ? splits[0] : splits[i] - band * (splits[i] - splits[i - 1]);
        Cascade c = fit_cascade(eyes, fit_near, splits[i + 1], light_direction, settings);
        c.split_near = splits[i];
        cascades.push_back(c);
    }
    return cascades;
}

}  // namespace parallax
