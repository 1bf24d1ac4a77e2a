#pragma once
// Shared by the image-based-lighting tests: Vulkan's cube convention read independently of
// the shaders, cube texel access, and environment-map scenes.
#include <cmath>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "render/ibl/environment_lighting.hpp"
#include "render/image/image_io.hpp"

namespace parallax::testing {

inline const std::filesystem::path kHdr = std::filesystem::path(PARALLAX_SHARED_DATA) / "hdr";

// Mirrors cube_direction() in shaders/ibl.glsl (Vulkan's face order and orientation).
inline glm::dvec3 cube_direction(int face, double u, double v) {
    const double s = 2.0 * u - 1.0, t = 2.0 * v - 1.0;
    glm::dvec3 d;
    switch (face) {
        case 0: d = {1.0, -t, -s}; break;
        case 1: d = {-1.0, -t, s}; break;
        case 2: d = {s, 1.0, t}; break;
        case 3: d = {s, -1.0, -t}; break;
        case 4: d = {s, -t, 1.0}; break;
        default: d = {-s, -t, -1.0}; break;
    }
    return glm::normalize(d);
}

// Texel (x, y) of `face` in read_cube_level()'s layout.
inline glm::dvec3 texel(const std::vector<float>& cube, uint32_t size, int face, uint32_t x, uint32_t y) {
    const float* p = &cube[4 * ((size_t(face) * size + y) * size + x)];
    return {p[0], p[1], p[2]};
}

// OpenEXR LatLongMap, as shaders/environment.glsl: pixel centre → direction.
inline glm::dvec3 latlong_direction(const HdrImage& map, double x, double y) {
    const double lon = (0.5 - (x + 0.5) / map.width) * 2.0 * M_PI;
    const double lat = (0.5 - (y + 0.5) / map.height) * M_PI;
    return {std::sin(lon) * std::cos(lat), std::sin(lat), std::cos(lon) * std::cos(lat)};
}

// Solid angle of a pixel of row y of a lat-long map.
inline double pixel_solid_angle(const HdrImage& map, uint32_t y) {
    const double lat0 = M_PI * (0.5 - double(y) / map.height), lat1 = M_PI * (0.5 - double(y + 1) / map.height);
    return 2.0 * M_PI / map.width * (std::sin(lat0) - std::sin(lat1));
}

// Σ L·Ω·weight(ω) over every pixel of a lat-long map; divided by Σ Ω·weight(ω) when
// `normalise` (a lobe the pixel grid resolves only roughly still integrates to 1).
template <class Weight>
glm::dvec3 latlong_sum(const HdrImage& map, Weight&& weight, bool normalise) {
    glm::dvec3 sum(0.0);
    double total = 0.0;
    for (uint32_t y = 0; y < map.height; ++y) {
        const double omega = pixel_solid_angle(map, y);
        for (uint32_t x = 0; x < map.width; ++x) {
            const double w = weight(latlong_direction(map, x, y));
            if (w <= 0.0) continue;
            const float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
            sum += glm::dvec3(p[0], p[1], p[2]) * (omega * w);
            total += omega * w;
        }
    }
    return normalise ? sum / total : sum;
}

// The normalised Phong lobe (s + 1)/2π · max(r·ω, 0)^s integrated over every pixel: what
// the Phong chain's level of shininess s stores.
inline glm::dvec3 cpu_phong(const HdrImage& map, const glm::dvec3& r, double shininess, bool normalise = false) {
    return latlong_sum(
        map,
        [&](const glm::dvec3& w) {
            const double c = glm::dot(r, w);
            return c > 0.0 ? (shininess + 1.0) / (2.0 * M_PI) * std::pow(c, shininess) : 0.0;
        },
        normalise);
}

inline Scene map_scene(const std::filesystem::path& file) {
    Scene scene;
    scene.environment.kind = Environment::Kind::Map;
    scene.environment.map = load_hdr_image(file);
    scene.environment.map_path = file.string();
    return scene;
}

inline IblSettings uncached() {
    IblSettings s;
    s.progress = false;
    return s;
}

// Each texel of a `size`² cube (read_cube_level() layout) must show what `lookup` (a CPU
// reading of the source image in a direction) shows there: the mean over the same 4×4
// sub-texel grid as the GPU kernel. The check is discriminating: the same face read
// mirrored (u → 1 − u) or swapped with the opposite face must differ ≥ 3× more, so a
// flipped or misplaced face fails. The test images are mostly a bright background with
// labels, so the errors sum over every texel.
template <class Lookup>
void expect_cube_shows(const std::vector<float>& cube, uint32_t size, Lookup&& lookup) {
    for (int face = 0; face < 6; ++face) {
        double right = 0.0, mirrored = 0.0, opposite = 0.0, mean = 0.0;
        for (uint32_t y = 0; y < size; ++y)
            for (uint32_t x = 0; x < size; ++x) {
                const glm::dvec3 gpu = texel(cube, size, face, x, y);
                auto diff = [&](int f, bool mirror) {
                    glm::dvec3 sum(0.0);
                    for (int j = 0; j < 4; ++j)
                        for (int i = 0; i < 4; ++i) {
                            const double su = (x + (i + 0.5) / 4.0) / size, sv = (y + (j + 0.5) / 4.0) / size;
                            sum += lookup(cube_direction(f, mirror ? 1.0 - su : su, sv));
                        }
                    const glm::dvec3 e = sum / 16.0 - gpu;
                    return std::abs(e.r) + std::abs(e.g) + std::abs(e.b);
                };
                right += diff(face, false);
                mirrored += diff(face, true);
                opposite += diff(face ^ 1, false);
                mean += gpu.r + gpu.g + gpu.b;
            }
        EXPECT_LT(right, 0.1 * mean) << "face " << face;
        EXPECT_LT(right * 3.0, mirrored) << "face " << face;
        EXPECT_LT(right * 3.0, opposite) << "face " << face;
    }
}

}  // namespace parallax::testing
