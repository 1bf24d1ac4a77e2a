// The specular half of image-based lighting against CPU references (docs/rendering.md,
// "Image-based lighting", Tests), on the real device with validation on. The white furnace
// cannot see it: there the diffuse lobe takes whatever the specular leaves, so any table
// and any pre-filtered chain sum to 1. Here the environment is not constant (a dim sky
// with four bright, coloured patches), and
//   - the split-sum BRDF table, read back, is checked per texel against a quadrature of
//     its integral;
//   - every GGX pre-filtered level and every Phong pre-convolved level, at 96 directions
//     per level, against a brute-force sum over the map's pixels (the level's roughness or
//     shininess written here as numbers, not read from the code under test);
//   - rendered spheres (metallic-roughness at several roughness and metallic values, and
//     Lambert + Phong at several shininesses) against the model's BRDF integrated against
//     the environment directly, by stratified Monte Carlo on the CPU.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <glm/gtc/packing.hpp>

#include "render/frame_resources.hpp"
#include "render/vk/buffer.hpp"
#include "tests/render/ibl_testing.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

// ---- The environment: analytic, so that the CPU references need no map lookups.

struct Patch {
    glm::dvec3 axis;
    double kappa;  // sharpness: radiance falls to 1/e at angle ≈ sqrt(2/kappa)
    glm::dvec3 radiance;
};
// Placed where the sphere seen from +Z reflects and faces (the first two), and where the
// cube's other faces look (the last two), each a different colour.
const Patch kPatches[] = {{glm::normalize(glm::dvec3(0.3, 0.8, 0.5)), 12.0, {8.0, 6.0, 3.0}},
                          {glm::normalize(glm::dvec3(-0.5, 0.1, 0.85)), 25.0, {1.0, 3.0, 10.0}},
                          {glm::normalize(glm::dvec3(0.5, -0.2, -0.8)), 6.0, {2.0, 4.0, 1.0}},
                          {glm::normalize(glm::dvec3(0.9, -0.4, 0.1)), 40.0, {6.0, 1.0, 4.0}}};

glm::dvec3 patches_radiance(const glm::dvec3& d) {
    glm::dvec3 radiance = glm::dvec3(0.15, 0.12, 0.1) + 0.05 * (d.y + 1.0) * glm::dvec3(0.4, 0.6, 1.0);
    for (const Patch& p : kPatches) radiance += p.radiance * std::exp(p.kappa * (glm::dot(d, p.axis) - 1.0));
    return radiance;
}

// A 512 × 256 lat-long map of it (pixel centres): 128² source cube faces.
Scene patches_scene() {
    Scene scene;
    scene.environment.kind = Environment::Kind::Map;
    HdrImage& map = scene.environment.map;
    map.width = 512;
    map.height = 256;
    map.rgba.resize(size_t(map.width) * map.height * 4);
    for (uint32_t y = 0; y < map.height; ++y)
        for (uint32_t x = 0; x < map.width; ++x) {
            const glm::dvec3 c = patches_radiance(latlong_direction(map, x, y));
            float* p = &map.rgba[4 * (size_t(y) * map.width + x)];
            p[0] = float(c.r), p[1] = float(c.g), p[2] = float(c.b), p[3] = 1.0f;
        }
    scene.environment.map_path = "patches";
    return scene;
}

// ---- The GGX BRDF, written out again here (brdf.glsl, ibl_brdf_lut.comp) in doubles.

double ggx_d(double n_dot_h, double a2) {
    const double d = n_dot_h * n_dot_h * (a2 - 1.0) + 1.0;
    return a2 / (M_PI * d * d);
}

// Height-correlated Smith visibility V = G / (4 n·l n·v).
double smith_visibility(double n_dot_v, double n_dot_l, double a2) {
    const double gv = n_dot_l * std::sqrt(n_dot_v * n_dot_v * (1.0 - a2) + a2);
    const double gl = n_dot_v * std::sqrt(n_dot_l * n_dot_l * (1.0 - a2) + a2);
    return 0.5 / (gv + gl);
}

// A right-handed basis with `n` as its third axis.
glm::dmat3 basis_around(const glm::dvec3& n) {
    const glm::dvec3 up = std::abs(n.z) < 0.999 ? glm::dvec3(0, 0, 1) : glm::dvec3(1, 0, 0);
    const glm::dvec3 t = glm::normalize(glm::cross(up, n));
    return glm::dmat3(t, glm::cross(n, t), n);
}

glm::dvec3 polar(const glm::dmat3& basis, double cos_theta, double phi) {
    const double sin_theta = std::sqrt(std::max(0.0, 1.0 - cos_theta * cos_theta));
    return basis * glm::dvec3(sin_theta * std::cos(phi), sin_theta * std::sin(phi), cos_theta);
}

// The GGX half-vector distribution D(h)(n·h) dh in terms of its CDF u in cos θh:
// cos θh = sqrt((1 − u)/(1 + (α² − 1)u)). A midpoint grid in s with u = 1 − (1 − s)³ puts
// cells where the lobe's tail (all of θh > 45° at low roughness) would otherwise get one.
struct GgxRing {
    double cos_theta, weight;  // weight: the ring's share du
};
GgxRing ggx_ring(double alpha, int i, int count) {
    const double s = (i + 0.5) / count, u = 1.0 - std::pow(1.0 - s, 3.0);
    return {std::sqrt((1.0 - u) / (1.0 + (alpha * alpha - 1.0) * u)), 3.0 * (1.0 - s) * (1.0 - s) / count};
}

// ∫ f(h) D(h)(n·h) dh around basis[2] by that grid in u and `nphi` azimuths: f(h, weight).
template <class F>
void ggx_quadrature(const glm::dmat3& basis, double alpha, int nu, int nphi, F&& f) {
    for (int i = 0; i < nu; ++i) {
        const GgxRing ring = ggx_ring(alpha, i, nu);
        for (int j = 0; j < nphi; ++j)
            f(polar(basis, ring.cos_theta, 2.0 * M_PI * (j + 0.5) / nphi), ring.weight / nphi);
    }
}

struct SplitSum {
    double a = 0.0, b = 0.0;
};

// The split-sum scale A and bias B (Karis 2013) at (n·v, perceptual roughness): with
// g = V · 4 (n·l)(v·h)/(n·h) (the BRDF without Fresnel, times n·l, per unit of the
// half-vector density), A = ∫ (1 − Fc) g and B = ∫ Fc g, Fc = (1 − v·h)⁵. v is in the xz
// plane, so the integrand is even in φ; on each ring the half vectors whose l is above the
// horizon (and v·h > 0) are exactly those with cos φ > a bound worked out below, so φ runs
// over [0, φmax] only and the grid never straddles the horizon. 256 rings × 32 azimuths:
// converged to 1.3e-4 against 4096 × 128 at every n·v and roughness.
SplitSum cpu_split_sum(double n_dot_v, double roughness) {
    const double alpha = roughness * roughness, a2 = alpha * alpha;
    const double vx = std::sqrt(1.0 - n_dot_v * n_dot_v), vz = n_dot_v;
    SplitSum sum;
    const int nu = 256, nphi = 32;
    for (int i = 0; i < nu; ++i) {
        const GgxRing ring = ggx_ring(alpha, i, nu);
        const double ct = ring.cos_theta, st = std::sqrt(std::max(0.0, 1.0 - ct * ct));
        // v·h = vx st cos φ + vz ct > 0 and l_z = 2 (v·h) ct − vz > 0, as bounds on cos φ.
        double lowest;
        if (vx * st < 1e-12) lowest = vz * (2.0 * ct * ct - 1.0) > 0.0 ? -2.0 : 2.0;
        else lowest = std::max(vz * (1.0 - 2.0 * ct * ct) / (2.0 * vx * st * ct), -vz * ct / (vx * st));
        if (lowest >= 1.0) continue;
        const double phi_max = lowest <= -1.0 ? M_PI : std::acos(lowest);
        for (int j = 0; j < nphi; ++j) {
            const double phi = phi_max * (j + 0.5) / nphi;
            const double v_dot_h = vx * st * std::cos(phi) + vz * ct;
            const double l_z = 2.0 * v_dot_h * ct - vz;
            if (v_dot_h <= 0.0 || l_z <= 0.0) continue;
            const double g = smith_visibility(n_dot_v, l_z, a2) * 4.0 * l_z * v_dot_h / ct;
            const double fc = std::pow(1.0 - v_dot_h, 5.0);
            const double w = ring.weight * phi_max / (M_PI * nphi);  // [0, φmax] twice, of 2π
            sum.a += (1.0 - fc) * g * w;
            sum.b += fc * g * w;
        }
    }
    return sum;
}

// What GGX level k stores in direction n (the split sum's n = v = r): the environment
// weighted by D(h)·(n·l), h = (n + l)/|n + l|, normalised — per pixel of the map.
glm::dvec3 cpu_ggx_prefiltered(const HdrImage& map, const glm::dvec3& n, double roughness) {
    const double alpha = roughness * roughness;
    return latlong_sum(
        map,
        [&](const glm::dvec3& l) {
            const double n_dot_l = glm::dot(n, l);
            if (n_dot_l <= 0.0) return 0.0;
            return ggx_d(glm::dot(n, glm::normalize(n + l)), alpha * alpha) * n_dot_l;
        },
        true);
}

// ---- Read-back.

// A 2D RGBA16F image (shader-readable, left so) as floats.
std::vector<float> read_rgba16f(vk::VulkanContext& ctx, const vk::Image& image) {
    const VkExtent2D extent = image.info().extent;
    const size_t texels = size_t(extent.width) * extent.height;
    vk::Buffer staging(ctx, texels * 8, VK_BUFFER_USAGE_TRANSFER_DST_BIT, vk::MemoryUse::HostVisible);
    ctx.submit_and_wait([&](VkCommandBuffer cmd) {
        vk::transition(cmd, image,
                       {VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, 0,
                        VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT});
        VkBufferImageCopy copy{};
        copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
        copy.imageExtent = {extent.width, extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, staging.get(), 1, &copy);
        vk::transition(cmd, image,
                       {VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                        VK_PIPELINE_STAGE_2_COPY_BIT, 0, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                        VK_ACCESS_2_SHADER_SAMPLED_READ_BIT});
    });
    std::vector<float> out(texels * 4);
    const auto* half = static_cast<const uint16_t*>(staging.mapped());
    for (size_t i = 0; i < out.size(); ++i) out[i] = glm::unpackHalf1x16(half[i]);
    return out;
}

class IblReferenceTest : public VulkanTest {};

// ---- (a) The split-sum table.

// Worst |GPU − CPU| of A and B over the texels of the 64 × 64 table with n·v in
// [lowest, highest), (x, y) at (n·v, roughness) = ((x + ½)/64, (y + ½)/64), against the
// quadrature (cpu_split_sum(): 256 × 32 half vectors per texel).
struct TableError {
    double worst = 0.0;
    uint32_t x = 0, y = 0;
};
TableError split_sum_table_error(const std::vector<float>& gpu, uint32_t size, double lowest, double highest) {
    TableError e;
    for (uint32_t y = 0; y < size; ++y)
        for (uint32_t x = 0; x < size; ++x) {
            const double n_dot_v = (x + 0.5) / size;
            if (n_dot_v < lowest || n_dot_v >= highest) continue;
            const SplitSum expected = cpu_split_sum(n_dot_v, (y + 0.5) / size);
            const float* p = &gpu[4 * (size_t(y) * size + x)];
            const double error = std::max(std::abs(p[0] - expected.a), std::abs(p[1] - expected.b));
            if (error > e.worst) e = {error, x, y};
        }
    return e;
}

std::vector<float> split_sum_table(vk::VulkanContext& ctx, uint32_t samples, uint32_t& size) {
    Scene scene;
    scene.environment.kind = Environment::Kind::Constant;
    IblSettings settings = uncached();
    settings.lut_samples = samples;
    FrameResources frame(ctx, scene, settings);
    const vk::Image& lut = frame.lighting()->brdf_lut();
    size = lut.info().extent.width;
    EXPECT_EQ(lut.info().extent.height, size);
    return read_rgba16f(ctx, lut);
}

// The kernel integrates the right integral: with 8192 samples per texel it converges to the
// quadrature (a swapped channel is off by up to 1). At grazing angles the integrand (horizon
// cut, V large) is peaky and Hammersley sampling converges slowly: 256 samples (the default
// until 2026-12-16) were off by up to 0.094 there, the default 2048 by 0.032
// (docs/rendering.md); held to 1.5× the measured worst so that a regression shows.
TEST_F(IblReferenceTest, SplitSumTableMatchesAQuadratureOfItsIntegralPerTexel) {
    struct Bound {
        uint32_t samples;
        double limit[3];  // worst |GPU − CPU| for n·v in [0, 0.1), [0.1, 0.25), [0.25, 1)
    };
    // Measured (docs/rendering.md): 8192 samples 0.0151 / 0.0033 / 0.0012, so the kernel
    // converges to the integral; the default 2048: 0.0317 / 0.0095 / 0.0031 (sampling error).
    const Bound bounds[] = {{8192, {0.025, 0.006, 0.003}}, {IblSettings{}.lut_samples, {0.05, 0.015, 0.005}}};
    for (const Bound& bound : bounds) {
        uint32_t size = 0;
        const std::vector<float> gpu = split_sum_table(ctx(), bound.samples, size);
        ASSERT_EQ(size, 64u);
        const double bands[4] = {0.0, 0.1, 0.25, 1.0};
        for (int band = 0; band < 3; ++band) {
            const TableError e = split_sum_table_error(gpu, size, bands[band], bands[band + 1]);
            std::printf("split-sum table, %u samples, n.v in [%.2f, %.2f): worst |GPU - CPU| %.4f at texel %u,%u\n",
                        bound.samples, bands[band], bands[band + 1], e.worst, e.x, e.y);
            EXPECT_LT(e.worst, bound.limit[band]) << bound.samples << " samples, n·v in [" << bands[band] << ", "
                                                  << bands[band + 1] << "), texel " << e.x << "," << e.y;
        }
    }
}

// ---- (b) The pre-filtered chains.

// 16 texels per face (a 4 × 4 grid at ⅛, ⅜, ⅝, ⅞ of the face), on every face: 96 directions.
template <class Check>
void for_each_probe(uint32_t size, Check&& check) {
    for (int face = 0; face < 6; ++face)
        for (uint32_t j = 0; j < 4; ++j)
            for (uint32_t i = 0; i < 4; ++i) {
                const uint32_t x = (2 * i + 1) * size / 8, y = (2 * j + 1) * size / 8;
                check(face, x, y, cube_direction(face, (x + 0.5) / size, (y + 0.5) / size));
            }
}

// Worst relative error per channel, with a floor of 0.01 (the sky is ≥ 0.15).
double relative_error(const glm::dvec3& got, const glm::dvec3& expected) {
    double worst = 0.0;
    for (int ch = 0; ch < 3; ++ch) worst = std::max(worst, std::abs(got[ch] - expected[ch]) / (expected[ch] + 0.01));
    return worst;
}

// Level k holds roughness k/5 (docs/rendering.md): level 0 the environment itself, the
// others its GGX convolution with n = v = r. Tolerance per channel 12 % at the worst probe
// and 4 % on average over a level's 96: the GPU takes 512 samples per texel from
// mip-filtered source levels, which blurs the rough levels' small patches (measured worst
// 0.3 % at level 0, 5 % at roughness 0.2, 9.7 % at 1.0).
TEST_F(IblReferenceTest, EveryGgxLevelMatchesABruteForceConvolution) {
    const Scene scene = patches_scene();
    FrameResources frame(ctx(), scene, uncached());
    const vk::Cubemap& chain = frame.lighting()->prefiltered();
    ASSERT_EQ(chain.mip_levels(), 6u);
    const double roughness[6] = {0.0, 0.2, 0.4, 0.6, 0.8, 1.0};
    for (uint32_t level = 0; level < chain.mip_levels(); ++level) {
        const std::vector<float> cube = read_cube_level(ctx(), chain, level);
        const uint32_t n = chain.size(level);
        double worst = 0.0, mean = 0.0, contrast = 0.0;
        for_each_probe(n, [&](int face, uint32_t x, uint32_t y, const glm::dvec3& d) {
            const glm::dvec3 expected = level == 0 ? patches_radiance(d)
                                                   : cpu_ggx_prefiltered(scene.environment.map, d, roughness[level]);
            const double error = relative_error(texel(cube, n, face, x, y), expected);
            worst = std::max(worst, error);
            mean += error / 96.0;
            contrast = std::max(contrast, expected.r);
            EXPECT_LT(error, 0.12) << "roughness " << roughness[level] << " face " << face << " texel " << x << ","
                                   << y << ": GPU " << texel(cube, n, face, x, y).r << " CPU " << expected.r;
        });
        // The probes see the patches, not only the sky (≈ 0.2).
        EXPECT_GT(contrast, 1.0) << "roughness " << roughness[level];
        EXPECT_LT(mean, 0.04) << "roughness " << roughness[level];
        std::printf("GGX level %u (roughness %.1f): relative error mean %.4f, worst %.4f\n", level, roughness[level],
                    mean, worst);
    }
}

// Level k holds shininess 1024/4^k: 1024, 256, 64, 16, 4, 1. Tolerance 3 % per channel at
// every probe (measured worst 2.3 %, at shininess 256).
TEST_F(IblReferenceTest, EveryPhongLevelMatchesABruteForceConvolution) {
    Scene scene = patches_scene();
    Material phong;
    phong.model = ShadingModel::LambertPhong;
    scene.materials.push_back(phong);  // the chain is built only for a scene that uses it
    FrameResources frame(ctx(), scene, uncached());
    const vk::Cubemap& chain = frame.lighting()->phong();
    ASSERT_TRUE(chain.valid());
    ASSERT_EQ(chain.mip_levels(), 6u);
    const double shininess[6] = {1024.0, 256.0, 64.0, 16.0, 4.0, 1.0};
    for (uint32_t level = 0; level < chain.mip_levels(); ++level) {
        const std::vector<float> cube = read_cube_level(ctx(), chain, level);
        const uint32_t n = chain.size(level);
        double worst = 0.0, mean = 0.0;
        for_each_probe(n, [&](int face, uint32_t x, uint32_t y, const glm::dvec3& d) {
            const glm::dvec3 expected = cpu_phong(scene.environment.map, d, shininess[level], true);
            const double error = relative_error(texel(cube, n, face, x, y), expected);
            worst = std::max(worst, error);
            mean += error / 96.0;
            EXPECT_LT(error, 0.03) << "shininess " << shininess[level] << " face " << face << " texel " << x << ","
                                   << y << ": GPU " << texel(cube, n, face, x, y).r << " CPU " << expected.r;
        });
        std::printf("Phong level %u (shininess %g): relative error mean %.4f, worst %.4f\n", level, shininess[level],
                    mean, worst);
    }
}

// ---- (c) Rendered spheres against the BRDF integrated against the environment.

// SphereView's eye ray through pixel (x, y), and where it meets the exact unit sphere.
struct SphereHit {
    glm::dvec3 n, v;
};
SphereHit sphere_hit(int x, int y) {
    const double size = SphereView::kSize;
    const glm::dvec3 d = glm::normalize(glm::dvec3(-0.4 + 0.8 * (x + 0.5) / size, 0.4 - 0.8 * (y + 0.5) / size, -1.0));
    const glm::dvec3 o(0.0, 0.0, 3.0);
    const double b = glm::dot(o, d), disc = b * b - (glm::dot(o, o) - 1.0);
    return {glm::normalize(o + (-b - std::sqrt(disc)) * d), -d};
}

constexpr int kStrata = 64;  // 64 × 64 stratified samples per integral

// E(n)/π: the environment over the cosine lobe (cos θ = sqrt(1 − u), pdf cos θ/π).
glm::dvec3 cpu_irradiance_over_pi(const glm::dvec3& n) {
    const glm::dmat3 basis = basis_around(n);
    glm::dvec3 sum(0.0);
    for (int i = 0; i < kStrata; ++i)
        for (int j = 0; j < kStrata; ++j)
            sum += patches_radiance(polar(basis, std::sqrt(1.0 - (i + 0.5) / kStrata), 2.0 * M_PI * (j + 0.5) / kStrata));
    return sum / double(kStrata * kStrata);
}

// The metallic-roughness model lit by the environment, as docs/rendering.md defines it:
// the single-scattering GGX integral ∫ L(l) F D V (n·l) dl done directly (not split), the
// multiple-scattering term (Fdez-Agüera 2019) and the diffuse lobe, which take their
// weights from the directional albedo (A, B) — also integrated here — and are lit by E/π.
glm::dvec3 cpu_metallic_roughness(const Material& m, const SphereHit& hit) {
    const double alpha = double(m.roughness_factor) * m.roughness_factor, a2 = alpha * alpha;
    const glm::dvec3 albedo(m.base_color_factor);
    const glm::dvec3 f0 = glm::mix(glm::dvec3(0.04), albedo, double(m.metallic_factor));
    const double n_dot_v = std::max(glm::dot(hit.n, hit.v), 1e-4);
    glm::dvec3 specular(0.0);
    SplitSum ab;
    ggx_quadrature(basis_around(hit.n), alpha, kStrata, kStrata, [&](const glm::dvec3& h, double weight) {
        const double v_dot_h = glm::dot(hit.v, h);
        const glm::dvec3 l = 2.0 * v_dot_h * h - hit.v;
        const double n_dot_l = glm::dot(hit.n, l);
        if (v_dot_h <= 0.0 || n_dot_l <= 0.0) return;
        const double g = smith_visibility(n_dot_v, n_dot_l, a2) * 4.0 * n_dot_l * v_dot_h / glm::dot(hit.n, h) * weight;
        const double fc = std::pow(1.0 - v_dot_h, 5.0);
        specular += patches_radiance(l) * (f0 * (1.0 - fc) + fc) * g;
        ab.a += (1.0 - fc) * g;
        ab.b += fc * g;
    });
    const glm::dvec3 single = f0 * ab.a + ab.b;
    const double lost = 1.0 - (ab.a + ab.b);
    const glm::dvec3 f_average = f0 + (1.0 - f0) / 21.0;
    const glm::dvec3 multiple = lost * single * f_average / (1.0 - f_average * lost);
    const glm::dvec3 diffuse_colour = albedo * (1.0 - double(m.metallic_factor));
    const glm::dvec3 irradiance = cpu_irradiance_over_pi(hit.n);
    return specular + multiple * irradiance + diffuse_colour * (1.0 - single - multiple) * irradiance;
}

// Lambert + Phong: k_d · E/π plus k_s · ∫ L(l) (s + 1)/2π max(r·l, 0)^s dl, the lobe
// sampled exactly (cos α = u^(1/(s+1))).
glm::dvec3 cpu_lambert_phong(const Material& m, const SphereHit& hit) {
    const double s = m.shininess;
    const glm::dmat3 basis = basis_around(glm::reflect(-hit.v, hit.n));
    glm::dvec3 lobe(0.0);
    for (int i = 0; i < kStrata; ++i)
        for (int j = 0; j < kStrata; ++j)
            lobe += patches_radiance(polar(basis, std::pow((i + 0.5) / kStrata, 1.0 / (s + 1.0)),
                                           2.0 * M_PI * (j + 0.5) / kStrata));
    lobe /= double(kStrata * kStrata);
    return glm::dvec3(m.base_color_factor) * cpu_irradiance_over_pi(hit.n) + glm::dvec3(m.specular) * lobe;
}

struct DiscError {
    double mean = 0.0, worst = 0.0, brightest = 0.0;
};

// Relative error per channel (floor 0.02) over every pixel of the central disc (12 px of
// the sphere's ≈ 22 px radius; n·v ≥ 0.8 there).
template <class Reference>
DiscError disc_error(const StereoImages& images, Reference&& reference) {
    const int c = SphereView::kSize / 2;
    DiscError e;
    int count = 0;
    for (int y = c - 12; y < c + 12; ++y)
        for (int x = c - 12; x < c + 12; ++x) {
            if ((x + 0.5 - c) * (x + 0.5 - c) + (y + 0.5 - c) * (y + 0.5 - c) > 144.0) continue;
            const glm::dvec3 expected = reference(sphere_hit(x, y));
            const float* p = &images.hdr[0][4 * (size_t(y) * SphereView::kSize + x)];
            for (int ch = 0; ch < 3; ++ch) {
                const double err = std::abs(p[ch] - expected[ch]) / (expected[ch] + 0.02);
                e.mean += err;
                e.worst = std::max(e.worst, err);
                e.brightest = std::max(e.brightest, expected[ch]);
                ++count;
            }
        }
    e.mean /= count;
    return e;
}

Material metallic_roughness(float metallic, float roughness) {
    Material m;
    m.base_color_factor = glm::vec4(0.9f, 0.6f, 0.3f, 1.0f);  // coloured: F0 ≠ A + B swapped
    m.metallic_factor = metallic;
    m.roughness_factor = roughness;
    return m;
}

// Tolerance per channel: mean over the disc 12 %, worst pixel 35 %. What is left is the
// split-sum approximation itself (the pre-filter weights the environment by D·(n·l) with
// n = v, the true lobe by F·D·V·(n·l) around the real v: rough metals measured 9 % off on
// average), the pre-filter's own sampling (above), the mesh's facets and the table's
// interpolation; measured in docs/rendering.md.
TEST_F(IblReferenceTest, MetallicRoughnessSpheresMatchTheBrdfIntegratedAgainstTheEnvironment) {
    for (float metallic : {0.0f, 1.0f})
        for (float roughness : {0.2f, 0.5f, 0.8f}) {
            const Material m = metallic_roughness(metallic, roughness);
            Scene scene = patches_scene();
            add_sphere(scene, glm::vec3(0.0f), 1.0f, m);
            const DiscError e = disc_error(render_sphere(ctx(), scene),
                                           [&](const SphereHit& hit) { return cpu_metallic_roughness(m, hit); });
            char what_text[64];
            std::snprintf(what_text, sizeof what_text, "metallic %.0f roughness %.1f", metallic, roughness);
            const std::string what = what_text;
            EXPECT_LT(e.mean, 0.12) << what;
            EXPECT_LT(e.worst, 0.35) << what;
            EXPECT_GT(e.brightest, 0.5) << what << ": the disc reflects a patch";
            std::printf("%s: mean %.4f, worst %.4f\n", what.c_str(), e.mean, e.worst);
        }
}

// Shininesses on the chain's levels (16, 64, 256) and between them (6, 40, 500): the
// shader's shininess → level mapping and the interpolation between two levels. Tolerance
// per channel: mean 6 %, worst pixel 30 % (the mesh's facets tilt the reflection by a
// degree or two, which a 5° lobe over a bright patch's edge turns into 20 %).
TEST_F(IblReferenceTest, LambertPhongSpheresMatchTheLobeIntegratedAgainstTheEnvironment) {
    for (float shininess : {6.0f, 16.0f, 40.0f, 64.0f, 256.0f, 500.0f}) {
        Material m;
        m.model = ShadingModel::LambertPhong;
        m.base_color_factor = glm::vec4(0.3f, 0.3f, 0.3f, 1.0f);
        m.specular = glm::vec3(0.7f);
        m.shininess = shininess;
        Scene scene = patches_scene();
        add_sphere(scene, glm::vec3(0.0f), 1.0f, m);
        const DiscError e = disc_error(render_sphere(ctx(), scene),
                                       [&](const SphereHit& hit) { return cpu_lambert_phong(m, hit); });
        EXPECT_LT(e.mean, 0.06) << "shininess " << shininess;
        EXPECT_LT(e.worst, 0.30) << "shininess " << shininess;
        EXPECT_GT(e.brightest, 0.5) << "shininess " << shininess;
        std::printf("Lambert + Phong shininess %g: mean %.4f, worst %.4f\n", shininess, e.mean, e.worst);
    }
}

}  // namespace
}  // namespace parallax::testing
