#include "render/foveation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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

glm::vec4 field_from_inset(const InsetRegion& region) {
    const glm::vec4& m = region.uv_from_field;
    return glm::vec4(1.0f / m.x, 1.0f / m.y, -m.z / m.x, -m.w / m.y);
}

namespace {

// The box of a triangle's points in its eye's inset uv (all channels), widened by the
// timewarp tolerance's reach.
struct UvBox {
    glm::dvec2 lo{std::numeric_limits<double>::max()}, hi{std::numeric_limits<double>::lowest()};
};

UvBox triangle_box(const LensMesh& mesh, const uint32_t* corner, const TangentRect& field, const glm::vec4& map) {
    UvBox box;
    const glm::dvec2 extent{field.right - field.left, field.up - field.down};
    for (int k = 0; k < 3; ++k) {
        const LensMeshVertex& v = mesh.vertices[corner[k]];
        for (int c = 0; c < 3; ++c) {
            const glm::dvec3 d = vertex_direction(v, c);
            if (d.z >= 0.0) return UvBox{glm::dvec2(-1e9), glm::dvec2(1e9)};  // no point on the plane: any region
            const glm::dvec2 s = glm::dvec2(d) / -d.z;
            const glm::dvec2 uv{(s.x - field.left) / extent.x, (field.up - s.y) / extent.y};
            const glm::dvec2 inset = uv * glm::dvec2(map.x, map.y) + glm::dvec2(map.z, map.w);
            const glm::dvec2 reach =
                1.5 * kLensRegionWarpTolerance * (1.0 + glm::dot(s, s)) / extent * glm::dvec2(map.x, map.y);
            box.lo = glm::min(box.lo, inset - reach);
            box.hi = glm::max(box.hi, inset + reach);
        }
    }
    return box;
}

}  // namespace

std::vector<LensRegion> lens_triangle_regions(const HmdProfile& hmd, const LensMesh& mesh,
                                              const std::array<glm::vec4, 2>& uv_from_field, float blend) {
    std::vector<LensRegion> regions;
    regions.reserve(mesh.indices.size() / 3);
    for (size_t eye = 0; eye < 2; ++eye) {
        const TangentRect field = TangentRect::of(hmd.fov[eye]);
        const LensMeshEye& range = mesh.eyes[eye];
        for (uint32_t i = 0; i + 2 < range.index_count; i += 3) {
            const UvBox box = triangle_box(mesh, &mesh.indices[range.first_index + i], field, uv_from_field[eye]);
            // lens_mesh.frag: weight = clamp(min(edge) / blend), edge the distance to the inset's
            // nearer border (negative outside): 0 wherever the box misses the inset, 1 wherever it
            // lies at least `blend` inside on both axes.
            const bool misses = box.hi.x < 0.0 || box.lo.x > 1.0 || box.hi.y < 0.0 || box.lo.y > 1.0;
            const double in = std::max(double(blend), 1e-5);
            const bool within = box.lo.x >= in && box.hi.x <= 1.0 - in && box.lo.y >= in && box.hi.y <= 1.0 - in;
            regions.push_back(misses ? LensRegion::Periphery : within ? LensRegion::Inset : LensRegion::Band);
        }
    }
    return regions;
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
