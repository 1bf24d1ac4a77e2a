#include "render/passes/dof_pass.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "render/passes/forward_pass.hpp"
#include "shaders/dof.frag.spv.h"

namespace parallax {
namespace {

// Mirrors `Params` in shaders/dof.frag.
struct DofPush {
    uint32_t eye_base;
    float focus_m;
    float aperture_m;
    float reject_fraction;
    uint32_t render_extent[2];
};

}  // namespace

float vergence_distance(const std::array<EyeView, 2>& eyes) {
    std::array<glm::vec3, 2> origin, dir;
    for (size_t e = 0; e < 2; ++e) {
        const EyeFov& f = eyes[e].fov;
        const glm::vec3 centre(0.5f * (std::tan(f.angle_left) + std::tan(f.angle_right)),
                               0.5f * (std::tan(f.angle_up) + std::tan(f.angle_down)), -1.0f);
        const glm::mat4 eye_to_world = glm::inverse(eyes[e].view);
        origin[e] = eyes[e].position;
        dir[e] = glm::normalize(glm::mat3(eye_to_world) * centre);
    }
    // Closest points origin[e] + t[e]·dir[e] of the two lines.
    const glm::vec3 w = origin[0] - origin[1];
    const float b = glm::dot(dir[0], dir[1]), d = glm::dot(dir[0], w), e = glm::dot(dir[1], w);
    const float denom = 1.0f - b * b;
    if (!(denom > 1e-12f)) return kMaxFocusM;  // parallel: focus at infinity (or NaN input)
    const float t0 = (b * e - d) / denom, t1 = (e - b * d) / denom;
    if (!(t0 > 0.0f && t1 > 0.0f)) return kMaxFocusM;  // diverging: they meet behind the eyes
    const glm::vec3 point = 0.5f * (origin[0] + t0 * dir[0] + origin[1] + t1 * dir[1]);
    const float depth = -(eyes[0].view * glm::vec4(point, 1.0f)).z;  // view depth z of the CoC
    return std::clamp(std::isfinite(depth) ? depth : kMaxFocusM, kMinFocusM, kMaxFocusM);
}

DofPass::DofPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input, const DofEffect& dof)
    : FullscreenPass(ctx, frame, dof_frag_spv,
                     FullscreenConfig{{FullscreenInput{std::move(input)}, FullscreenInput{"depth", VK_NULL_HANDLE, true}},
                                      sizeof(DofPush),
                                      {uint32_t(dof.samples)},
                                      {}}),
      dof_(dof),
      focus_m_(dof.focus_m) {}

PassIO DofPass::declare() const {
    PassIO io;
    io.sampled = {input(), "depth"};
    // Every rendered texel is written; no clear (the composite reads only the rendered part).
    GraphImageDesc desc{kHdrColorFormat, SizeClass::Render, 2};
    desc.divisor = kCameraBlurDivisor;
    io.color.push_back({kDofImage, desc, std::nullopt});
    return io;
}

void DofPass::set_eyes(const std::array<EyeView, 2>& eyes) {
    focus_m_ = dof_.focus_auto ? vergence_distance(eyes) : dof_.focus_m;
}

std::vector<uint8_t> DofPass::push_constants(const PassContext& ctx) const {
    const DofPush push{ctx.eye_base, focus_m_, dof_.aperture_m, kDofRejectFraction, {ctx.render.width, ctx.render.height}};
    std::vector<uint8_t> bytes(sizeof push);
    std::memcpy(bytes.data(), &push, sizeof push);
    return bytes;
}

}  // namespace parallax
