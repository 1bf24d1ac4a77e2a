#pragma once
// The ambient obscurance's stratified sample set (shaders/ao.glsl; docs/rendering.md,
// "Ambient obscurance"), computed once on the CPU when the pass is built: every texel of
// a pattern other than "independent" reads its points from this table, so the shader
// spends its time on the depth tests, not on radical inverses, sines and powers (measured:
// the ¼-size estimate at N 64 went from 14.8 to 6.7 ms on lavapipe).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace parallax {

// The table's size in the shader (`AoKernel` in shaders/ao.glsl): N ≤ 1024 and M ≤ 8 give
// at most max(N, M²) points. 16 KiB, the smallest uniform range Vulkan guarantees.
constexpr uint32_t kAoKernelCapacity = 1024;

// Point k of `total` (k < total ≤ kAoKernelCapacity): u = ((k + ½)/total, Φ₂(k), Φ₃(k))
// (Hammersley in u₁, radical inverses in bases 2 and 3) mapped to a cosine-distributed
// direction around +z, xyz = (cos φ sin θ, sin φ sin θ, cos θ) with φ = 2π u₁ and
// sin²θ = u₂, and w = r/R = u₃^{1/α}, distributed by μ(d) = (d/R)^α.
glm::vec4 ao_kernel_point(uint32_t k, uint32_t total, float alpha);

// Points 0 … total − 1, padded with zeros to kAoKernelCapacity (the buffer's size).
std::vector<glm::vec4> ao_kernel(uint32_t total, float alpha);

// The points a pass with N samples in M×M blocks uses: max(N / M², 1) · M².
uint32_t ao_kernel_total(uint32_t samples, uint32_t block);

}  // namespace parallax
