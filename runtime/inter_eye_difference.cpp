#include "runtime/inter_eye_difference.hpp"

#include <cmath>
#include <stdexcept>

#include <glm/glm.hpp>

namespace parallax {

InterEyeDifference inter_eye_difference(const std::array<std::vector<float>, 2>& hdr,
                                        const std::array<std::vector<float>, 2>& depth, uint32_t width,
                                        uint32_t height, const std::array<EyeView, 2>& eyes, double depth_tolerance) {
    const size_t pixels = size_t(width) * height;
    for (size_t e = 0; e < 2; ++e)
        if (hdr[e].size() != 4 * pixels || depth[e].size() != pixels)
            throw std::invalid_argument("inter_eye_difference: image sizes do not match " + std::to_string(width) + "x" +
                                        std::to_string(height));
    // Vulkan clip space: x right, y down (row 0 at y = -1), reverse-Z depth in z.
    const glm::dmat4 left_to_world = glm::inverse(glm::dmat4(eyes[0].projection) * glm::dmat4(eyes[0].view));
    const glm::dmat4 world_to_right = glm::dmat4(eyes[1].projection) * glm::dmat4(eyes[1].view);
    InterEyeDifference out;
    double squared = 0.0;
    for (uint32_t y = 0; y < height; ++y)
        for (uint32_t x = 0; x < width; ++x) {
            const size_t i = size_t(y) * width + x;
            const double d = depth[0][i];
            if (!(d > 0.0)) continue;  // sky: no surface to match
            ++out.geometry;
            const glm::dvec4 ndc{2.0 * (x + 0.5) / width - 1.0, 2.0 * (y + 0.5) / height - 1.0, d, 1.0};
            glm::dvec4 world = left_to_world * ndc;
            world /= world.w;
            const glm::dvec4 clip = world_to_right * world;
            if (!(clip.w > 0.0)) continue;
            const double rx = (clip.x / clip.w + 1.0) * 0.5 * width, ry = (clip.y / clip.w + 1.0) * 0.5 * height;
            if (!(rx >= 0.0 && rx < width && ry >= 0.0 && ry < height)) continue;
            const size_t j = size_t(ry) * width + size_t(rx);
            const double expected = clip.z / clip.w;
            if (std::abs(depth[1][j] - expected) > depth_tolerance * expected) continue;  // an occluder, or a silhouette
            ++out.matched;
            for (int c = 0; c < 3; ++c) {
                const double diff = double(hdr[0][4 * i + c]) - double(hdr[1][4 * j + c]);
                squared += diff * diff;
            }
        }
    out.rmse = out.matched > 0 ? std::sqrt(squared / (3.0 * double(out.matched))) : 0.0;
    return out;
}

}  // namespace parallax
