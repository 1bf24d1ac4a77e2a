#include "render/passes/ao_kernel.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace parallax {
namespace {

double radical_inverse(uint32_t k, uint32_t base) {
    double r = 0.0, f = 1.0 / base;
    for (; k > 0; k /= base, f /= base) r += f * (k % base);
    return r;
}

}  // namespace

glm::vec4 ao_kernel_point(uint32_t k, uint32_t total, float alpha) {
    const double u1 = (k + 0.5) / total, u2 = radical_inverse(k, 2), u3 = radical_inverse(k, 3);
    const double phi = 2.0 * std::numbers::pi * u1, sin_theta = std::sqrt(u2);
    // u₃ = 0 (k = 0) would put the point on the surface itself: the shader's old 1e-7 floor.
    const double r = std::pow(std::max(u3, 1e-7), 1.0 / alpha);
    return glm::vec4(float(std::cos(phi) * sin_theta), float(std::sin(phi) * sin_theta),
                     float(std::sqrt(std::max(1.0 - u2, 0.0))), float(r));
}

std::vector<glm::vec4> ao_kernel(uint32_t total, float alpha) {
    if (total == 0 || total > kAoKernelCapacity) throw std::invalid_argument("ao_kernel: total out of range");
    std::vector<glm::vec4> points(kAoKernelCapacity, glm::vec4(0.0f));
    for (uint32_t k = 0; k < total; ++k) points[k] = ao_kernel_point(k, total, alpha);
    return points;
}

uint32_t ao_kernel_total(uint32_t samples, uint32_t block) {
    const uint32_t cells = block * block;
    return std::max(samples / cells, 1u) * cells;
}

}  // namespace parallax
