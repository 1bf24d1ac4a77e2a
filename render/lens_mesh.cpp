#include "render/lens_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace parallax {
namespace {

// The grid's vertex (x, y) of one eye, x and y in [0, cells].
uint32_t grid_index(uint32_t cells, uint32_t x, uint32_t y) { return y * (cells + 1) + x; }

glm::dvec2 panel_tangent(const TangentRect& rect, double u, double v) {
    return {rect.left + (rect.right - rect.left) * u, rect.up + (rect.down - rect.up) * v};
}

// Some channel of the panel point at t lands inside the lens and the eye image.
bool lit(const LensDistortion& lens, const TangentRect& rect, glm::dvec2 t) {
    if (!inside_lens(lens, t)) return false;
    for (int c = 0; c < 3; ++c)
        if (rect.contains(glm::vec2(lens_source(lens, t, c)))) return true;
    return false;
}

// The lit region can cross an edge between two dropped vertices (its boundary bows
// between them); sampled at least once per panel pixel along the edge, so that no lit
// pixel centre is left uncovered (measure_lens_mesh_error counts them).
bool edge_lit(const LensDistortion& lens, const TangentRect& rect, glm::dvec2 a, glm::dvec2 b, double pixels) {
    const int samples = static_cast<int>(std::ceil(pixels)) + 1;
    for (int i = 1; i < samples; ++i)
        if (lit(lens, rect, glm::mix(a, b, double(i) / samples))) return true;
    return false;
}

void build_eye(const HmdProfile& hmd, uint32_t eye, LensMesh& mesh) {
    const uint32_t n = mesh.cells;
    const TangentRect rect = TangentRect::of(hmd.fov[eye]);
    const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
    std::vector<uint8_t> kept;
    for (uint32_t y = 0; y <= n; ++y)
        for (uint32_t x = 0; x <= n; ++x) {
            const double u = double(x) / n, v = double(y) / n;
            const glm::dvec2 t = panel_tangent(rect, u, v);
            LensMeshVertex vertex{};
            vertex.panel = glm::vec2(u, v);
            vertex.tangent = glm::vec2(t);
            vertex.eye = float(eye);
            for (int c = 0; c < 3; ++c) vertex.depth[c] = float(-1.0 / (lens_gain(hmd.distortion, t) * hmd.distortion.chroma[c]));
            mesh.vertices.push_back(vertex);
            kept.push_back(lit(hmd.distortion, rect, t));
        }
    LensMeshEye& range = mesh.eyes[eye];
    range.first_index = static_cast<uint32_t>(mesh.indices.size());
    std::vector<uint8_t>& emitted = mesh.emitted[eye];
    const double cell_px = std::hypot(double(hmd.eye_resolution[0]), double(hmd.eye_resolution[1])) / n;
    auto tangent_of = [&](uint32_t i) { return glm::dvec2(mesh.vertices[base + i].tangent); };
    auto emit = [&](const std::array<uint32_t, 3>& tri) {
        if (kept[tri[0]] || kept[tri[1]] || kept[tri[2]]) return true;
        for (int e = 0; e < 3; ++e)
            if (edge_lit(hmd.distortion, rect, tangent_of(tri[e]), tangent_of(tri[(e + 1) % 3]), cell_px)) return true;
        return false;
    };
    emitted.assign(size_t(n) * n * 2, 0);
    for (uint32_t y = 0; y < n; ++y)
        for (uint32_t x = 0; x < n; ++x) {
            const uint32_t c00 = grid_index(n, x, y), c10 = grid_index(n, x + 1, y);
            const uint32_t c01 = grid_index(n, x, y + 1), c11 = grid_index(n, x + 1, y + 1);
            // Both halves share the diagonal c00–c11; measure_lens_mesh_error splits the same way.
            const std::array<std::array<uint32_t, 3>, 2> halves{{{c00, c10, c11}, {c00, c11, c01}}};
            for (int h = 0; h < 2; ++h) {
                const auto& tri = halves[h];
                if (!emit(tri)) continue;
                emitted[(size_t(y) * n + x) * 2 + h] = 1;
                for (uint32_t i : tri) mesh.indices.push_back(base + i);
            }
        }
    range.index_count = static_cast<uint32_t>(mesh.indices.size()) - range.first_index;
}

// The panel offset that moves the formula's source by `ds` (tangent units) near t: the
// inverse of the formula's Jacobian J = chroma · (g I + 2 g' t tᵀ), g = 1 + k1 r² + k2 r⁴.
glm::dvec2 panel_offset(const LensDistortion& lens, glm::dvec2 t, int channel, glm::dvec2 ds) {
    const double r2 = glm::dot(t, t);
    const double c = lens.chroma[channel];
    const double a = c * (1.0 + lens.k1 * r2 + lens.k2 * r2 * r2);
    const double b = c * 2.0 * (lens.k1 + 2.0 * lens.k2 * r2);
    // (a I + b t tᵀ)⁻¹ = (I − b/(a + b r²) t tᵀ) / a (Sherman–Morrison).
    return (ds - t * (b / (a + b * r2) * glm::dot(t, ds))) / a;
}

double percentile_99(std::vector<float>& values) {
    if (values.empty()) return 0.0;
    const size_t k = static_cast<size_t>(std::floor(0.99 * double(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + k, values.end());
    return values[k];
}

}  // namespace

std::vector<uint32_t> lens_mesh_density_ladder() { return {8, 16, 24, 32, 48, 64, 96, 128}; }

TangentRect TangentRect::of(const EyeFov& fov) {
    return {std::tan(fov.angle_left), std::tan(fov.angle_right), std::tan(fov.angle_up), std::tan(fov.angle_down)};
}

double lens_gain(const LensDistortion& lens, glm::dvec2 t) {
    const double r2 = glm::dot(t, t);
    return 1.0 + lens.k1 * r2 + lens.k2 * r2 * r2;
}

glm::dvec2 lens_source(const LensDistortion& lens, glm::dvec2 t, int channel) {
    return t * (lens_gain(lens, t) * lens.chroma[channel]);
}

bool inside_lens(const LensDistortion& lens, glm::dvec2 t) {
    const double r2 = glm::dot(t, t);
    return 1.0 + 3.0 * lens.k1 * r2 + 5.0 * lens.k2 * r2 * r2 > 0.0;
}

LensMesh build_lens_mesh(const HmdProfile& hmd, uint32_t cells) {
    if (cells == 0) throw std::invalid_argument("lens mesh: at least one cell per axis");
    LensMesh mesh;
    mesh.cells = cells;
    for (uint32_t eye = 0; eye < 2; ++eye) build_eye(hmd, eye, mesh);
    return mesh;
}

double LensMeshError::worst_px() const { return *std::max_element(max_px.begin(), max_px.end()); }

namespace {

// Every `stride`-th panel pixel centre (per axis) that a channel lights: `lit_pixel()` for
// the pixel, `uncovered()` when no emitted triangle covers it, and `error(channel, px)` for
// each channel it lights, the distance on the panel between where the mesh and where the
// formula put the same image point (the interpolated source's offset mapped back through
// the formula's Jacobian), interpolated as the rasterizer does it, per triangle.
template <typename Lit, typename Uncovered, typename Error>
uint64_t visit_lens_mesh_error(const HmdProfile& hmd, const LensMesh& mesh, uint32_t stride, Lit&& lit_pixel,
                               Uncovered&& uncovered, Error&& error) {
    uint64_t panel_pixels = 0;
    const uint32_t n = mesh.cells;
    const uint32_t width = hmd.eye_resolution[0], height = hmd.eye_resolution[1];
    for (uint32_t eye = 0; eye < 2; ++eye) {
        const TangentRect rect = TangentRect::of(hmd.fov[eye]);
        const glm::dvec2 px_per_tangent(width / double(rect.right - rect.left), height / double(rect.up - rect.down));
        const LensMeshVertex* grid = mesh.vertices.data() + size_t(eye) * (n + 1) * (n + 1);
        for (uint32_t row = 0; row < height; row += stride)
            for (uint32_t col = 0; col < width; col += stride) {
                ++panel_pixels;
                const double u = (col + 0.5) / width, v = (row + 0.5) / height;
                const glm::dvec2 t = panel_tangent(rect, u, v);
                if (!inside_lens(hmd.distortion, t)) continue;
                std::array<glm::dvec2, 3> exact;
                std::array<bool, 3> lit{};
                for (int c = 0; c < 3; ++c) {
                    exact[c] = lens_source(hmd.distortion, t, c);
                    lit[c] = rect.contains(glm::vec2(exact[c]));
                }
                if (!(lit[0] || lit[1] || lit[2])) continue;
                lit_pixel();
                // The triangle holding the pixel centre and its barycentric weights.
                const double gx = u * n, gy = v * n;
                const uint32_t x = std::min(uint32_t(gx), n - 1), y = std::min(uint32_t(gy), n - 1);
                const double fx = gx - x, fy = gy - y;
                const int half = fx >= fy ? 0 : 1;
                if (!mesh.emitted[eye][(size_t(y) * n + x) * 2 + half]) {
                    uncovered();
                    continue;
                }
                const LensMeshVertex& v00 = grid[grid_index(n, x, y)];
                const LensMeshVertex& v11 = grid[grid_index(n, x + 1, y + 1)];
                const LensMeshVertex& corner = half == 0 ? grid[grid_index(n, x + 1, y)] : grid[grid_index(n, x, y + 1)];
                const double w00 = half == 0 ? 1.0 - fx : 1.0 - fy;
                const double w11 = half == 0 ? fy : fx;
                const double wc = 1.0 - w00 - w11;
                for (int c = 0; c < 3; ++c) {
                    if (!lit[c]) continue;
                    // Linear in the direction, then the per-fragment divide.
                    const glm::dvec3 d = w00 * vertex_direction(v00, c) + w11 * vertex_direction(v11, c) +
                                         wc * vertex_direction(corner, c);
                    const glm::dvec2 mesh_source = glm::dvec2(d) / -d.z;
                    const glm::dvec2 offset = panel_offset(hmd.distortion, t, c, mesh_source - exact[c]);
                    error(c, glm::length(offset * px_per_tangent));
                }
            }
    }
    return panel_pixels;
}

// The largest error over every `stride`-th pixel per axis (stride 1: measure_lens_mesh_error's
// worst_px, without its percentiles).
double worst_lens_mesh_error(const HmdProfile& hmd, uint32_t cells, uint32_t stride) {
    double worst = 0.0;
    visit_lens_mesh_error(hmd, build_lens_mesh(hmd, cells), stride, [] {}, [] {},
                          [&worst](int, double px) { worst = std::max(worst, px); });
    return worst;
}

}  // namespace

LensMeshError measure_lens_mesh_error(const HmdProfile& hmd, const LensMesh& mesh) {
    LensMeshError error;
    error.cells = mesh.cells;
    error.triangles = mesh.indices.size() / 3;
    std::array<std::vector<float>, 3> errors;
    error.panel_pixels = visit_lens_mesh_error(
        hmd, mesh, 1, [&error] { ++error.lit_pixels; }, [&error] { ++error.uncovered_lit_pixels; },
        [&](int c, double px) {
            errors[size_t(c)].push_back(float(px));
            error.max_px[size_t(c)] = std::max(error.max_px[size_t(c)], px);
        });
    for (int c = 0; c < 3; ++c) error.p99_px[c] = percentile_99(errors[c]);
    return error;
}

uint32_t lens_mesh_cells_for(const HmdProfile& hmd) {
    const std::vector<uint32_t> ladder = lens_mesh_density_ladder();
    // The prediction's measure samples every 4th pixel per axis: it only picks the rung.
    constexpr uint32_t kProbe = 16;
    const double probe = worst_lens_mesh_error(hmd, kProbe, 4);
    const auto predicted = [probe](uint32_t cells) { return probe * (double(kProbe) / cells) * (double(kProbe) / cells); };
    size_t rung = 0;
    while (rung + 1 < ladder.size() && predicted(ladder[rung]) > kLensMeshMaxErrorPx) ++rung;
    const auto holds = [&hmd, &ladder](size_t r) { return worst_lens_mesh_error(hmd, ladder[r], 1) <= kLensMeshMaxErrorPx; };
    if (!holds(rung)) {
        while (rung + 1 < ladder.size() && !holds(++rung)) {
        }
        return ladder[rung];
    }
    while (rung > 0 && predicted(ladder[rung - 1]) <= 1.25 * kLensMeshMaxErrorPx && holds(rung - 1)) --rung;
    return ladder[rung];
}

}  // namespace parallax
