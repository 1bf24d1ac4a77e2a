#include "render/foveation.hpp"

#include <algorithm>
#include <cmath>

namespace parallax {
namespace {

// The inset's span on one axis of `pixels`: `size` whole pixels centred on `centre` (a
// pixel position, possibly outside the image), kept inside [0, pixels).
std::pair<uint32_t, uint32_t> inset_span(uint32_t pixels, float inset, double centre) {
    const uint32_t size = std::clamp<uint32_t>(uint32_t(std::lround(double(pixels) * inset)), 1u, pixels);
    const double start = std::round(centre - 0.5 * size);
    const uint32_t first = uint32_t(std::clamp(start, 0.0, double(pixels - size)));
    return {first, size};
}

}  // namespace

InsetRegion inset_region(const HmdProfile& hmd, int eye, float inset) {
    const EyeFov& f = hmd.fov[size_t(eye)];
    const double l = std::tan(f.angle_left), r = std::tan(f.angle_right);
    const double u = std::tan(f.angle_up), d = std::tan(f.angle_down);
    const uint32_t w = hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    InsetRegion region;
    // The lens axis (tangent 0) in pixels: x grows with the tangent, y (row 0 at the top) against it.
    std::tie(region.x, region.width) = inset_span(w, inset, -l / (r - l) * w);
    std::tie(region.y, region.height) = inset_span(h, inset, u / (u - d) * h);
    const double il = l + (r - l) * region.x / w, ir = l + (r - l) * (region.x + region.width) / w;
    const double iu = u - (u - d) * region.y / h, id = u - (u - d) * (region.y + region.height) / h;
    region.fov = EyeFov{float(std::atan(il)), float(std::atan(ir)), float(std::atan(iu)), float(std::atan(id))};
    region.uv_from_field = glm::vec4(float(double(w) / region.width), float(double(h) / region.height),
                                     -float(double(region.x) / region.width), -float(double(region.y) / region.height));
    return region;
}

std::array<EyeView, 2> inset_views(const std::array<EyeView, 2>& eyes, const std::array<InsetRegion, 2>& regions,
                                   float near) {
    std::array<EyeView, 2> out = eyes;
    for (size_t e = 0; e < 2; ++e) {
        out[e].fov = regions[e].fov;
        out[e].projection = reverse_z_projection(regions[e].fov, near);
    }
    return out;
}

InsetUniforms::InsetUniforms(vk::VulkanContext& ctx)
    : buffer_(ctx, sizeof(FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, vk::MemoryUse::HostVisible) {}

void InsetUniforms::update(const FrameUniforms& frame, const std::array<EyeView, 2>& inset_eyes) {
    FrameUniforms data = frame;
    for (size_t e = 0; e < 2; ++e) {
        GpuEye& g = data.eyes[e];
        g.projection = inset_eyes[e].projection;
        g.view_projection = g.projection * g.view;
        g.inverse_view_projection = glm::inverse(g.view_projection);
        const EyeFov& f = inset_eyes[e].fov;
        g.tan_fov = glm::vec4(std::tan(f.angle_left), std::tan(f.angle_right), std::tan(f.angle_up),
                              std::tan(f.angle_down));
    }
    buffer_.write(&data, sizeof(data));
    uploaded_bytes_ += sizeof(data);
}

}  // namespace parallax
