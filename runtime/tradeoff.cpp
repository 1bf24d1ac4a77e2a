#include "runtime/tradeoff.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <glm/gtc/quaternion.hpp>

#include "base/input_error.hpp"
#include "render/lens_density.hpp"
#include "runtime/antialiasing_error.hpp"
#include "runtime/frame/budget_governor.hpp"
#include "runtime/inter_eye_difference.hpp"
#include "runtime/panel_error.hpp"

namespace parallax {
namespace {

double median(std::vector<double> values) {
    if (values.empty()) return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

// The light the shadows knob changes: the cascades belong to the first shadow-casting
// directional light (docs/rendering.md, "Shadows").
std::optional<size_t> shadow_target(const Scene& scene) {
    for (size_t i = 0; i < scene.lights.size(); ++i)
        if (scene.lights[i].type == Light::Type::Directional && scene.lights[i].shadow.enabled) return i;
    return std::nullopt;
}

TradeoffSetting shadow_setting(const Scene& scene, int cascades, int resolution, int pcf_radius) {
    TradeoffSetting s;
    s.shadow = scene.lights[*shadow_target(scene)].shadow;
    s.shadow.cascades = cascades;
    s.shadow.resolution = resolution;
    s.shadow.pcf_radius = pcf_radius;
    s.label = std::to_string(cascades) + "x" + std::to_string(resolution) + " r" + std::to_string(pcf_radius);
    return s;
}

TradeoffSetting ibl_setting(uint32_t prefilter_samples) {
    TradeoffSetting s;
    s.ibl = default_ibl_settings();
    s.ibl.cache_dir.clear();  // the precompute is the cost being measured
    s.ibl.progress = false;   // the command prints its own progress
    s.ibl.prefilter_samples = prefilter_samples;
    s.label = std::to_string(prefilter_samples) + " spp";
    return s;
}

TradeoffSetting shading_rate_setting(float per_vertex_beyond) {
    TradeoffSetting s;
    s.per_vertex_beyond = per_vertex_beyond;
    char label[48];
    if (std::isinf(per_vertex_beyond)) std::snprintf(label, sizeof label, "per pixel");
    else std::snprintf(label, sizeof label, "per vertex > %g m", double(per_vertex_beyond));
    s.label = label;
    return s;
}

// Bloom: the scene's bloom with `taps` taps of one scheme.
TradeoffSetting bloom_setting(const Scene& scene, int taps, bool importance) {
    TradeoffSetting s;
    s.bloom = *scene.effects.bloom;
    s.bloom->taps = taps;
    s.bloom->importance_sampled = importance;
    s.label = std::to_string(taps) + (importance ? " importance" : " uniform");
    return s;
}

TradeoffSetting dof_setting(const Scene& scene, int samples) {
    TradeoffSetting s;
    s.dof = *scene.effects.dof;
    s.dof->samples = samples;
    s.label = std::to_string(samples) + " samples";
    return s;
}

// Head motion on: the tradeoff's motion is a head turn (kTradeoffTurnDegPerS).
TradeoffSetting motion_blur_setting(const Scene& scene, int samples) {
    TradeoffSetting s;
    s.motion_blur = *scene.effects.motion_blur;
    s.motion_blur->samples = samples;
    s.motion_blur->head_motion = true;
    s.label = std::to_string(samples) + " samples";
    return s;
}

const char* pattern_name(ShaftsPattern pattern) {
    switch (pattern) {
        case ShaftsPattern::Interleaved: return "interleaved";
        case ShaftsPattern::Independent: return "independent";
        case ShaftsPattern::Identical: break;
    }
    return "identical";
}

// Shafts: N samples, M×M blocks, one pattern, at 1/divisor of the render size.
TradeoffSetting shafts_setting(int samples, int block, ShaftsPattern pattern, int divisor) {
    TradeoffSetting s;
    s.shafts = ShaftsEffect{samples, block, pattern, divisor};
    char label[64];
    std::snprintf(label, sizeof label, "N %d M %d %s 1/%d", samples, block, pattern_name(pattern), divisor);
    s.label = label;
    return s;
}

// Ao: the scene's effects.ao with N samples, M×M blocks, one pattern, 1/divisor size.
TradeoffSetting ao_setting(const Scene& scene, int samples, int block, ShaftsPattern pattern, int divisor,
                           AoMethod method = AoMethod::Containment) {
    TradeoffSetting s;
    s.ao = *scene.effects.ao;
    s.ao->samples = samples;
    s.ao->block = block;
    s.ao->pattern = pattern;
    s.ao->divisor = divisor;
    s.ao->method = method;
    // Colour bleeding runs at scale 1 only: the fractional sizes get the cheap indirect.
    if (divisor > 1 && s.ao->indirect == AoIndirect::Bleeding) s.ao->indirect = AoIndirect::Cheap;
    char label[64];
    std::snprintf(label, sizeof label, "N %d M %d %s 1/%d%s", samples, block, pattern_name(pattern), divisor,
                  method == AoMethod::Raymarch ? " march" : "");
    s.label = label;
    return s;
}

// Resolution: the render scale at `relative` × the run's scale.
TradeoffSetting resolution_setting(double relative) {
    TradeoffSetting s;
    s.relative_scale = relative;
    char label[32];
    std::snprintf(label, sizeof label, "%.2fx scale", relative);
    s.label = label;
    return s;
}

// Antialiasing: the scene's block with these options; `msaa` 1 and no specular AA and no
// post filter is the frame without anti-aliasing that every cost is a ratio to.
TradeoffSetting antialiasing_setting(const Scene& scene, uint32_t msaa, bool specular, PostFilter post) {
    TradeoffSetting s;
    s.antialiasing = scene.antialiasing;
    s.antialiasing->msaa = msaa;
    s.antialiasing->specular = specular;
    s.antialiasing->post = post;
    s.label = std::to_string(msaa) + "x MSAA" + (specular ? " +specular" : "") + (post == PostFilter::Fxaa ? " +FXAA" : "");
    return s;
}

// Foveation: one inset × periphery point (at the run's scale; the periphery below it).
TradeoffSetting foveation_setting(float inset, float periphery_scale) {
    TradeoffSetting s;
    s.foveation = Foveation{inset, periphery_scale, Foveation{}.blend};
    char label[48];
    std::snprintf(label, sizeof label, "inset %.2f periph %.2f", inset, periphery_scale);
    s.label = label;
    return s;
}

struct FrameSamples {
    std::vector<double> frame_ms, cost_ms, gpu_ms;
    std::map<std::string, std::vector<double>> pass_ms;
};

double pass_ms(const FrameStats& stats, const char* name) {
    for (const PassTime& p : stats.passes)
        if (p.pass == name) return p.gpu_ms;
    return 0.0;
}

// One setting's renderer and what it measured. The renderer keeps a reference to the
// scene, so a slot is created in place and never moves.
struct Slot {
    TradeoffSetting setting;
    std::optional<Scene> scene;  // a copy only when the knob changes the scene
    std::unique_ptr<StereoRenderer> renderer;
    FrameSamples samples;
    SettingMeasurement result;
    TradeoffKnob knob = TradeoffKnob::Shadows;
    int64_t display_time_ns = 1'000'000'000;  // MotionBlur: the frames' predicted display times
    int64_t frame_ns = 11'111'111;            // one refresh of the headset
    // Antialiasing: frames rendered so far (the turn's step), the last frame's display
    // images (display-linear, at the test resolution) and the shimmer between frames.
    int frame_index = 0;
    std::array<std::vector<float>, 2> display;
    ShimmerAccumulator shimmer;
};

// What the knob costs per frame: the passes it changes.
double knob_cost_ms(const FrameStats& stats, TradeoffKnob knob) {
    if (knob == TradeoffKnob::Bloom)
        return pass_ms(stats, "bloom_bright") + pass_ms(stats, "bloom_blur_x") + pass_ms(stats, "bloom_blur_y");
    if (knob == TradeoffKnob::Dof) return pass_ms(stats, "dof");
    if (knob == TradeoffKnob::MotionBlur)
        return pass_ms(stats, "velocity") + pass_ms(stats, "motion_tiles") + pass_ms(stats, "motion_neighbours") +
               pass_ms(stats, "motion_blur") + pass_ms(stats, "motion_history");
    // Resolution, foveation: every pass at render size, and the panel's; antialiasing: the
    // geometry passes' samples, the resolve scopes and the post filter.
    if (knob == TradeoffKnob::Resolution || knob == TradeoffKnob::Antialiasing || knob == TradeoffKnob::Foveation)
        return stats.gpu_ms;
    if (knob == TradeoffKnob::Ao)
        return pass_ms(stats, "ao_depth") + pass_ms(stats, "ao") + pass_ms(stats, "ao_sum_x") +
               pass_ms(stats, "ao_sum_y") + pass_ms(stats, "ao_upsample");
    if (knob == TradeoffKnob::Shafts)
        return pass_ms(stats, "shafts") + pass_ms(stats, "shafts_sum_x") + pass_ms(stats, "shafts_sum_y") +
               pass_ms(stats, "shafts_apply");
    return pass_ms(stats, "shadow") + pass_ms(stats, "forward");
}

std::unique_ptr<Slot> make_slot(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& base,
                                const TradeoffRun& run, const TradeoffSetting& setting) {
    auto slot = std::make_unique<Slot>();
    slot->setting = setting;
    slot->knob = run.knob;
    if (run.knob == TradeoffKnob::Shadows) {
        slot->scene = base;
        slot->scene->lights[*shadow_target(base)].shadow = setting.shadow;
    }
    if (run.knob == TradeoffKnob::Bloom || run.knob == TradeoffKnob::Dof || run.knob == TradeoffKnob::MotionBlur ||
        run.knob == TradeoffKnob::Shafts || run.knob == TradeoffKnob::Ao) {
        slot->scene = base;
        if (setting.shafts) slot->scene->effects.shafts = setting.shafts;
        if (setting.ao) slot->scene->effects.ao = setting.ao;
        if (setting.bloom) slot->scene->effects.bloom = setting.bloom;
        if (setting.dof) slot->scene->effects.dof = setting.dof;
        if (setting.motion_blur) slot->scene->effects.motion_blur = setting.motion_blur;
    }
    if (run.knob == TradeoffKnob::Antialiasing) {
        slot->scene = base;
        slot->scene->antialiasing = *setting.antialiasing;
    }
    slot->frame_ns = int64_t(std::llround(1e9 / hmd.refresh_hz));
    RendererOptions options;
    options.display_output = run.knob == TradeoffKnob::Antialiasing;
    // The antialiasing reference's silhouettes; the shafts' and AO's inter-eye difference.
    options.depth_output = setting.supersample > 1 || run.knob == TradeoffKnob::Shafts || run.knob == TradeoffKnob::Ao;
    options.ao_output = run.knob == TradeoffKnob::Ao;
    HmdProfile eye = hmd;
    if (setting.supersample > 1) {
        for (uint32_t& n : eye.eye_resolution) n *= setting.supersample;
        options.distortion = false;
        options.panel_follows_scale = true;
    }
    options.stereo = run.stereo;
    options.hdr_output = run.knob != TradeoffKnob::Antialiasing;  // that knob compares display images only
    options.resolution_scale = float(run.scale * setting.relative_scale);
    options.shadow_per_eye = setting.shadow_per_eye;
    if (run.knob == TradeoffKnob::Ibl) options.ibl = setting.ibl;
    options.per_vertex_beyond = setting.per_vertex_beyond;
    if (run.knob == TradeoffKnob::Foveation) {
        options.foveation = setting.foveation ? FoveationChoice::Fixed : FoveationChoice::Off;
        options.foveation_settings = setting.foveation;
    }
    slot->renderer = std::make_unique<StereoRenderer>(ctx, eye, slot->scene ? *slot->scene : base, options);
    slot->result.setting = setting;
    for (const SetupStep& step : slot->renderer->setup_steps())
        if (step.step == "ibl") {
            slot->result.precompute_ms = step.ms;
            slot->result.precompute_cached = step.cached;
        }
    return slot;
}

void render_frame(Slot& slot, const Pose& pose, bool measured) {
    const auto t0 = std::chrono::steady_clock::now();
    FrameStats stats;
    if (slot.knob == TradeoffKnob::MotionBlur) {
        // The frame before, a refresh earlier with the head turned back: this frame's motion.
        Pose before = pose;
        const double yaw = glm::radians(kTradeoffTurnDegPerS) * double(slot.frame_ns) * 1e-9;
        before.orientation = pose.orientation * glm::angleAxis(-yaw, glm::dvec3(0, 1, 0));
        slot.renderer->render(before, slot.display_time_ns);
        slot.display_time_ns += slot.frame_ns;
        stats = slot.renderer->render(pose, slot.display_time_ns);
        slot.display_time_ns += slot.frame_ns;
    } else if (slot.knob == TradeoffKnob::Antialiasing) {
        // The slow turn: one refresh's yaw further each frame.
        const double yaw = glm::radians(kTradeoffShimmerTurnDegPerS) * double(slot.frame_ns) * 1e-9 * slot.frame_index++;
        Pose turned = pose;
        turned.orientation = pose.orientation * glm::angleAxis(yaw, glm::dvec3(0, 1, 0));
        stats = slot.renderer->render(turned);
    } else {
        stats = slot.renderer->render(pose);
    }
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    if (!measured) return;
    slot.samples.frame_ms.push_back(ms);
    slot.samples.cost_ms.push_back(knob_cost_ms(stats, slot.knob));
    slot.samples.gpu_ms.push_back(stats.gpu_ms);
    for (const PassTime& p : stats.passes) slot.samples.pass_ms[p.pass].push_back(p.gpu_ms);
}

void summarise(Slot& slot, TradeoffKnob knob) {
    SettingMeasurement& m = slot.result;
    m.frame_ms = median(slot.samples.frame_ms);
    m.gpu_ms = median(slot.samples.gpu_ms);
    for (const auto& [name, ms] : slot.samples.pass_ms) m.pass_gpu_ms[name] = median(ms);
    m.cost_ms = knob == TradeoffKnob::Ibl ? m.precompute_ms : median(slot.samples.cost_ms);
}

// Per eye, one weight per HDR pixel: the panel pixels the lens gives it (empty: unweighted).
using EyeWeights = std::array<std::vector<float>, 2>;

EyeWeights lens_density_weights(const HmdProfile& hmd, const StereoImages& images) {
    EyeWeights weights;
    const double render_scale = double(images.hdr_width) / double(hmd.eye_resolution[0]);
    for (int eye = 0; eye < 2; ++eye)
        weights[size_t(eye)] = lens_density_map(hmd, eye, images.hdr_width, images.hdr_height, render_scale).density;
    return weights;
}

// Antialiasing: a slot's display images, display-linear at the test resolution (the
// supersampled reference box-averaged down by kSupersample).
std::array<std::vector<float>, 2> display_linear(const StereoImages& images, uint32_t supersample) {
    std::array<std::vector<float>, 2> out;
    for (size_t eye = 0; eye < 2; ++eye) {
        out[eye] = decode_srgb(images.display[eye]);
        if (supersample > 1) out[eye] = box_downsample(out[eye], images.hdr_width, images.hdr_height, supersample);
    }
    return out;
}

// Antialiasing: each slot's frame just rendered, and the shimmer since its previous frame
// against the reference's change over the same step of the turn. slots[0] is the reference.
void observe_turn(std::vector<std::unique_ptr<Slot>>& slots) {
    std::array<std::vector<float>, 2> reference_now = display_linear(slots[0]->renderer->read_back(), slots[0]->setting.supersample);
    for (size_t i = 1; i < slots.size(); ++i) {
        Slot& slot = *slots[i];
        std::array<std::vector<float>, 2> now = display_linear(slot.renderer->read_back(), slot.setting.supersample);
        if (!slot.display[0].empty())
            for (size_t eye = 0; eye < 2; ++eye)
                slot.shimmer.add(slots[0]->display[eye], reference_now[eye], slot.display[eye], now[eye]);
        slot.display = std::move(now);
    }
    slots[0]->display = std::move(reference_now);
}

ImageError display_error(const std::array<std::vector<float>, 2>& reference, const std::array<std::vector<float>, 2>& test,
                         const EyeWeights& weights = {}) {
    ImageErrorAccumulator error;
    for (size_t eye = 0; eye < 2; ++eye) error.add(reference[eye], test[eye], weights[eye]);
    return error.result();
}

// Antialiasing: every slot's errors on the display images of the last frame of the turn.
std::vector<SettingMeasurement> antialiasing_results(std::vector<std::unique_ptr<Slot>>& slots, const HmdProfile& hmd) {
    const StereoImages reference = slots[0]->renderer->read_back();
    const uint32_t factor = slots[0]->setting.supersample;
    const uint32_t w = reference.hdr_width / factor, h = reference.hdr_height / factor;
    EyeWeights silhouettes, density;
    for (int eye = 0; eye < 2; ++eye) {
        silhouettes[size_t(eye)] =
            silhouette_mask(reference.depth[size_t(eye)], reference.hdr_width, reference.hdr_height, factor);
        density[size_t(eye)] =
            lens_density_map(hmd, eye, w, h, double(w) / double(hmd.eye_resolution[0])).density;
    }
    size_t silhouette_pixels = 0;
    for (const auto& mask : silhouettes) silhouette_pixels += size_t(std::count(mask.begin(), mask.end(), 1.0f));
    std::vector<SettingMeasurement> results;
    for (auto& slot : slots) {
        summarise(*slot, TradeoffKnob::Antialiasing);
        SettingMeasurement& m = slot->result;
        m.error = display_error(slots[0]->display, slot->display);
        m.density_weighted_error = display_error(slots[0]->display, slot->display, density);
        m.silhouette_pixels = silhouette_pixels;
        if (silhouette_pixels > 0) m.silhouette_error = display_error(slots[0]->display, slot->display, silhouettes);
        if (slot->shimmer.pixels() > 0) m.shimmer_rms = slot->shimmer.rms();
        m.shimmer_still_pixels = slot->shimmer.still_pixels();
        m.shimmer_pixels = slot->shimmer.pixels();
        results.push_back(m);
    }
    return results;
}

ImageError error_against(const StereoImages& reference, const StereoImages& test, const EyeWeights& weights = {}) {
    ImageErrorAccumulator error;
    for (size_t eye = 0; eye < 2; ++eye) error.add(reference.hdr[eye], test.hdr[eye], weights[eye]);
    return error.result();
}


// Shafts: the inter-eye difference of each eye's error against the reference
// (runtime/inter_eye_difference.hpp): view-dependent shading cancels (the reference has it
// too), what is left is how differently the two eyes' estimates miss. Independent errors
// give √2 × the per-eye RMSE, errors that agree on the surface 0.
InterEyeDifference inter_eye_error(const StereoImages& reference, const StereoImages& test,
                                   const std::array<EyeView, 2>& eyes) {
    std::array<std::vector<float>, 2> error = test.hdr;
    for (size_t eye = 0; eye < 2; ++eye)
        for (size_t i = 0; i < error[eye].size(); ++i) error[eye][i] -= reference.hdr[eye][i];
    return inter_eye_difference(error, test.depth, test.hdr_width, test.hdr_height, eyes);
}

// Foveation: per eye, one weight per panel pixel: the render pixels (at full resolution) the
// lens gives it, 1 / the density where its direction falls (green channel; 0 outside the
// field). Weighing panel errors by it spreads them evenly over the eye image, as the
// other knobs' unweighted HDR error does; the plain panel error is the density-weighted one.
EyeWeights panel_unweighting(const HmdProfile& hmd) {
    EyeWeights weights;
    const uint32_t w = hmd.eye_resolution[0], h = hmd.eye_resolution[1];
    for (int eye = 0; eye < 2; ++eye) {
        const LensDensityMap density = lens_density_map(hmd, eye, w, h, 1.0);
        const EyeFov& f = hmd.fov[size_t(eye)];
        const double l = std::tan(f.angle_left), r = std::tan(f.angle_right);
        const double u = std::tan(f.angle_up), d = std::tan(f.angle_down);
        std::vector<float>& out = weights[size_t(eye)];
        out.assign(size_t(w) * h, 0.0f);
        for (uint32_t row = 0; row < h; ++row)
            for (uint32_t col = 0; col < w; ++col) {
                const double tx = l + (r - l) * (col + 0.5) / w, ty = u + (d - u) * (row + 0.5) / h;
                const double r2 = tx * tx + ty * ty;
                const double k = (1.0 + hmd.distortion.k1 * r2 + hmd.distortion.k2 * r2 * r2) * hmd.distortion.chroma[1];
                const double sx = (tx * k - l) / (r - l) * w, sy = (u - ty * k) / (u - d) * h;
                if (sx < 0.0 || sy < 0.0 || sx >= w || sy >= h) continue;
                const float rho = density.density[size_t(sy) * w + size_t(sx)];
                out[size_t(row) * w + col] = rho > 0.0f ? 1.0f / rho : 0.0f;
            }
    }
    return weights;
}

// Per eye, an error image e (w × h) split by a 5×5 box filter (clamped at the edges) into
// its smooth part (banding and blotches survive it) and the rest (per-pixel noise): the
// RMS of each over both eyes.
void error_split(const std::array<std::vector<double>, 2>& errors, int w, int h, double& structured, double& noise) {
    double smooth_sum = 0.0, rest_sum = 0.0;
    size_t n = 0;
    for (const std::vector<double>& e : errors)
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                double box = 0.0;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx)
                        box += e[size_t(std::clamp(y + dy, 0, h - 1)) * size_t(w) + size_t(std::clamp(x + dx, 0, w - 1))];
                box /= 25.0;
                const double rest = e[size_t(y) * size_t(w) + size_t(x)] - box;
                smooth_sum += box * box;
                rest_sum += rest * rest;
                ++n;
            }
    structured = n ? std::sqrt(smooth_sum / double(n)) : 0.0;
    noise = n ? std::sqrt(rest_sum / double(n)) : 0.0;
}

// Shafts: the luminance error e = Y(test) − Y(reference), split.
void luminance_error_split(const StereoImages& reference, const StereoImages& test, double& structured, double& noise) {
    std::array<std::vector<double>, 2> errors;
    for (size_t eye = 0; eye < 2; ++eye) {
        std::vector<double>& e = errors[eye];
        e.resize(size_t(reference.hdr_width) * reference.hdr_height);
        for (size_t i = 0; i < e.size(); ++i)
            e[i] = relative_luminance(&test.hdr[eye][4 * i]) - relative_luminance(&reference.hdr[eye][4 * i]);
    }
    error_split(errors, int(reference.hdr_width), int(reference.hdr_height), structured, noise);
}

// Ao: the obscurance's error over both eyes (1 − A; A differences have the same size),
// its structured / noise split into `m`.
ImageError obscurance_error(const StereoImages& reference, const StereoImages& test, SettingMeasurement& m) {
    std::array<std::vector<double>, 2> errors;
    double squared = 0.0;
    size_t visible = 0, pixels = 0;
    for (size_t eye = 0; eye < 2; ++eye) {
        std::vector<double>& e = errors[eye];
        e.resize(reference.ao[eye].size());
        for (size_t i = 0; i < e.size(); ++i) {
            e[i] = double(reference.ao[eye][i]) - double(test.ao[eye][i]);
            squared += e[i] * e[i];
            if (std::abs(e[i]) > kAoVisibleError) ++visible;
            ++pixels;
        }
    }
    error_split(errors, int(reference.hdr_width), int(reference.hdr_height), m.structured_rmse, m.noise_rmse);
    ImageError error;
    error.pixels = pixels;
    error.rmse = pixels ? std::sqrt(squared / double(pixels)) : 0.0;
    error.psnr_db = error.rmse > 0.0 ? 20.0 * std::log10(1.0 / error.rmse) : std::numeric_limits<double>::infinity();
    error.visible_fraction = pixels ? double(visible) / double(pixels) : 0.0;
    return error;
}

// The median GPU ms of every pass at render resolution: all but the late panel passes.
double render_work_ms(const SettingMeasurement& m) {
    double sum = 0.0;
    for (const auto& [name, ms] : m.pass_gpu_ms)
        if (name != "lens_mesh" && name != "distortion" && name != "panel_resample") sum += ms;
    return sum;
}

// Plot series: " 1/D" for a fraction of the render size.
std::string size_suffix(int divisor) { return divisor == 1 ? "" : " 1/" + std::to_string(divisor); }
std::string series_over_n(int block, int divisor) {
    return "interleaved M " + std::to_string(block) + size_suffix(divisor) + " (N varies)";
}
std::string series_over_m(ShaftsPattern pattern, int divisor) {
    return std::string(pattern_name(pattern)) + size_suffix(divisor) + " (M varies)";
}
}  // namespace

std::string shafts_series(const ShaftsEffect& shafts) {
    if (shafts.pattern == ShaftsPattern::Interleaved) return series_over_n(shafts.block, shafts.divisor);
    return series_over_m(shafts.pattern, shafts.divisor);
}

std::string ao_series(const AoEffect& ao) {
    if (ao.method == AoMethod::Raymarch) return "ray march (reference variant)";
    // Its ½ and ¼ sizes are measured at one N: a curve over M there.
    if (ao.pattern == ShaftsPattern::Interleaved && ao.divisor == 1) return series_over_n(ao.block, 1);
    return series_over_m(ao.pattern, ao.divisor);
}

TradeoffKnob parse_tradeoff_knob(const std::string& text) {
    if (text == "shadows") return TradeoffKnob::Shadows;
    if (text == "ibl") return TradeoffKnob::Ibl;
    if (text == "shading_rate") return TradeoffKnob::ShadingRate;
    if (text == "bloom") return TradeoffKnob::Bloom;
    if (text == "dof") return TradeoffKnob::Dof;
    if (text == "motion_blur") return TradeoffKnob::MotionBlur;
    if (text == "resolution") return TradeoffKnob::Resolution;
    if (text == "antialiasing") return TradeoffKnob::Antialiasing;
    if (text == "foveation") return TradeoffKnob::Foveation;
    if (text == "shafts") return TradeoffKnob::Shafts;
    if (text == "ao") return TradeoffKnob::Ao;
    throw InputError("--knob: expected shadows, ibl, shading_rate, bloom, dof, motion_blur, resolution, antialiasing, "
                     "foveation, shafts or ao, got '" + text + "'");
}

const char* to_string(TradeoffKnob knob) {
    switch (knob) {
        case TradeoffKnob::Shadows: return "shadows";
        case TradeoffKnob::Ibl: return "ibl";
        case TradeoffKnob::ShadingRate: return "shading_rate";
        case TradeoffKnob::Bloom: return "bloom";
        case TradeoffKnob::Dof: return "dof";
        case TradeoffKnob::MotionBlur: return "motion_blur";
        case TradeoffKnob::Antialiasing: return "antialiasing";
        case TradeoffKnob::Foveation: return "foveation";
        case TradeoffKnob::Shafts: return "shafts";
        case TradeoffKnob::Ao: return "ao";
        case TradeoffKnob::Resolution: break;
    }
    return "resolution";
}

void require_knob_target(TradeoffKnob knob, const Scene& scene) {
    if (knob == TradeoffKnob::Shadows && !shadow_target(scene))
        throw InputError(scene.name + ": --knob shadows: the scene has no shadow-casting directional light");
    if (knob == TradeoffKnob::Ibl && scene.environment.kind == Environment::Kind::None)
        throw InputError(scene.name + ": --knob ibl: the scene has no environment");
    if (knob == TradeoffKnob::ShadingRate && scene.instances.empty())
        throw InputError(scene.name + ": --knob shading_rate: the scene has no geometry");
    if (knob == TradeoffKnob::Antialiasing && scene.instances.empty())
        throw InputError(scene.name + ": --knob antialiasing: the scene has no geometry");
    if (knob == TradeoffKnob::Bloom && !scene.effects.bloom)
        throw InputError(scene.name + ": --knob bloom: the scene has no effects.bloom");
    if (knob == TradeoffKnob::Dof && !scene.effects.dof)
        throw InputError(scene.name + ": --knob dof: the scene has no effects.dof");
    if (knob == TradeoffKnob::MotionBlur && !scene.effects.motion_blur)
        throw InputError(scene.name + ": --knob motion_blur: the scene has no effects.motion_blur");
    if (knob == TradeoffKnob::Shafts && !scene.medium)
        throw InputError(scene.name + ": --knob shafts: the scene has no medium");
    if (knob == TradeoffKnob::Ao && !scene.effects.ao)
        throw InputError(scene.name + ": --knob ao: the scene has no effects.ao");
}

std::vector<TradeoffSetting> tradeoff_ladder(TradeoffKnob knob, const Scene& scene,
                                             const std::vector<uint32_t>& msaa_counts) {
    std::vector<TradeoffSetting> ladder;
    if (knob == TradeoffKnob::Antialiasing) {
        // Per count: without specular AA (1x: the frame every cost is a ratio to), with it,
        // and with the post filter on top.
        for (uint32_t n : msaa_counts) {
            ladder.push_back(antialiasing_setting(scene, n, false, PostFilter::None));
            ladder.push_back(antialiasing_setting(scene, n, true, PostFilter::None));
            ladder.push_back(antialiasing_setting(scene, n, true, PostFilter::Fxaa));
        }
        return ladder;
    }
    if (knob == TradeoffKnob::Ibl) {
        for (uint32_t n : {8u, 16u, 32u, 64u, 128u, 256u, 512u, 1024u}) ladder.push_back(ibl_setting(n));
        return ladder;
    }
    if (knob == TradeoffKnob::ShadingRate) {
        // Everything per vertex, then the governor's steps (runtime/shading_rate_knob.hpp)
        // from the cheapest up.
        for (float m : {0.0f, 2.0f, 6.0f, 16.0f}) ladder.push_back(shading_rate_setting(m));
        return ladder;
    }
    if (knob == TradeoffKnob::Bloom) {
        // Both tap schemes at the same tap counts, uniform first (the plot draws one curve each).
        for (bool importance : {false, true})
            for (int taps : {3, 5, 7, 9, 13, 17, 25}) ladder.push_back(bloom_setting(scene, taps, importance));
        return ladder;
    }
    if (knob == TradeoffKnob::Dof) {
        for (int n : {2, 4, 8, 16, 32, 64, 128}) ladder.push_back(dof_setting(scene, n));
        return ladder;
    }
    if (knob == TradeoffKnob::MotionBlur) {
        for (int n : {2, 3, 4, 6, 8, 12, 16, 32}) ladder.push_back(motion_blur_setting(scene, n));
        return ladder;
    }
    if (knob == TradeoffKnob::Foveation) {
        // Inset × periphery, then the uniform scales below full: the curve the claim compares to.
        for (float inset : {0.35f, 0.5f, 0.65f})
            for (float periphery : {0.35f, 0.5f, 0.7f}) ladder.push_back(foveation_setting(inset, periphery));
        const std::vector<double> scales = default_resolution_scales();
        for (size_t i = scales.size() - 1; i > 0; --i) ladder.push_back(resolution_setting(scales[i]));
        return ladder;
    }
    if (knob == TradeoffKnob::Shafts) {
        // Interleaved over M and N at full, ½ and ¼ size (at ½ and ¼ without the N < M²
        // settings that repeat N = 64's one sample per texel), and the two other patterns
        // at the N = 64 (M = 2, 4, 8: their N/M² per pixel).
        for (int block : {1, 2, 4, 8})
            for (int n : {16, 64, 256}) ladder.push_back(shafts_setting(n, block, ShaftsPattern::Interleaved, 1));
        for (int divisor : {2, 4})
            for (int block : {1, 2, 4, 8})
                for (int n : {16, 64, 256})
                    if (n >= block * block || n == 64)
                        ladder.push_back(shafts_setting(n, block, ShaftsPattern::Interleaved, divisor));
        for (ShaftsPattern pattern : {ShaftsPattern::Independent, ShaftsPattern::Identical})
            for (int block : {2, 4, 8}) ladder.push_back(shafts_setting(64, block, pattern, 1));
        return ladder;
    }
    if (knob == TradeoffKnob::Ao) {
        // As the shafts: interleaved over M and N at full size; ½ and ¼ and the two other
        // patterns at N = 64; and the ray-march variant at N = 16 and 64, M = 1.
        for (int block : {1, 2, 4, 8})
            for (int n : {16, 64, 256}) ladder.push_back(ao_setting(scene, n, block, ShaftsPattern::Interleaved, 1));
        for (int divisor : {2, 4})
            for (int block : {1, 4}) ladder.push_back(ao_setting(scene, 64, block, ShaftsPattern::Interleaved, divisor));
        for (ShaftsPattern pattern : {ShaftsPattern::Independent, ShaftsPattern::Identical})
            for (int block : {2, 4, 8}) ladder.push_back(ao_setting(scene, 64, block, pattern, 1));
        for (int n : {16, 64}) ladder.push_back(ao_setting(scene, n, 1, ShaftsPattern::Interleaved, 1, AoMethod::Raymarch));
        return ladder;
    }
    if (knob == TradeoffKnob::Resolution) {
        // The governor's resolution steps below full (runtime/frame/budget_governor.hpp),
        // cheapest first: the curve its ladder is planned from.
        const std::vector<double> scales = default_resolution_scales();
        for (size_t i = scales.size() - 1; i > 0; --i) ladder.push_back(resolution_setting(scales[i]));
        return ladder;
    }
    // Resolution first (what sharpens the edge), then cascades (what spends it near the
    // eye), then the kernel (what smooths the steps): {cascades, resolution, PCF radius}.
    const int steps[][3] = {{1, 512, 0},  {1, 1024, 1}, {1, 2048, 1}, {2, 1024, 1}, {2, 2048, 1},
                            {4, 1024, 1}, {4, 2048, 1}, {4, 2048, 2}, {4, 4096, 1}, {4, 4096, 2}};
    for (const auto& s : steps) ladder.push_back(shadow_setting(scene, s[0], s[1], s[2]));
    return ladder;
}

TradeoffSetting tradeoff_reference(TradeoffKnob knob, const Scene& scene) {
    // Shadows: a point-like sun casts hard shadows, so the converged image is the
    // highest-resolution map with a kernel just wide enough to anti-alias its edge —
    // 4 cascades of 8192² (texels 4× smaller than the 2048² default's) and 5×5 PCF.
    // IBL: 4096 GGX samples per texel, 32× the default.
    // Shading rate: every instance per pixel.
    // Bloom: 255 uniform taps one texel apart, the Gaussian cut off only beyond ±127 texels.
    // DoF: 256 gather samples (the most a scene may ask); motion blur: 64 along the trail.
    if (knob == TradeoffKnob::Bloom || knob == TradeoffKnob::Dof || knob == TradeoffKnob::MotionBlur) {
        TradeoffSetting s = knob == TradeoffKnob::Bloom ? bloom_setting(scene, 255, false)
                            : knob == TradeoffKnob::Dof ? dof_setting(scene, 256)
                                                        : motion_blur_setting(scene, 64);
        s.label = "reference " + s.label;
        return s;
    }
    // Shafts: 1024 samples (the most a scene may ask) per pixel, no interleaving, full size.
    if (knob == TradeoffKnob::Shafts) {
        TradeoffSetting s = shafts_setting(1024, 1, ShaftsPattern::Interleaved, 1);
        s.label = "reference " + s.label;
        return s;
    }
    // Ao: 1024 containment samples (the most a scene may ask) per pixel, no interleaving, full size.
    if (knob == TradeoffKnob::Ao) {
        TradeoffSetting s = ao_setting(scene, 1024, 1, ShaftsPattern::Interleaved, 1);
        s.label = "reference " + s.label;
        return s;
    }
    // Antialiasing: 16 samples per pixel — kSupersample² pixels without MSAA, post filter or
    // specular AA, averaged down (runtime/antialiasing_error.hpp): the unfiltered shading
    // integrated over each pixel, which specular AA's widened roughness only approximates.
    if (knob == TradeoffKnob::Antialiasing) {
        TradeoffSetting s = antialiasing_setting(scene, 1, false, PostFilter::None);
        s.supersample = kSupersample;
        s.label = "reference " + std::to_string(kSupersample * kSupersample) + " spp supersampled";
        return s;
    }
    // Resolution: the run's own scale.
    TradeoffSetting s = knob == TradeoffKnob::Shadows      ? shadow_setting(scene, 4, 8192, 2)
                        : knob == TradeoffKnob::Ibl        ? ibl_setting(4096)
                        : knob == TradeoffKnob::Resolution || knob == TradeoffKnob::Foveation ? resolution_setting(1.0)
                                                           : shading_rate_setting(std::numeric_limits<float>::infinity());
    s.label = "reference " + s.label;
    return s;
}

TradeoffSetting sharing_comparison_setting(const Scene& scene) { return shadow_setting(scene, 4, 2048, 1); }

std::vector<SettingMeasurement> measure_settings(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene,
                                                 const TradeoffRun& run, const std::vector<TradeoffSetting>& settings) {
    std::vector<std::unique_ptr<Slot>> slots;
    for (size_t i = 0; i < settings.size(); ++i) {
        std::fprintf(stderr, "tradeoff: set-up %zu/%zu %s\n", i + 1, settings.size(), settings[i].label.c_str());
        slots.push_back(make_slot(ctx, hmd, scene, run, settings[i]));
        render_frame(*slots.back(), run.pose, false);  // warm-up: first-use costs stay out of the medians
    }
    const bool turning = run.knob == TradeoffKnob::Antialiasing;
    if (turning) observe_turn(slots);
    for (int round = 0; round < run.frames; ++round) {
        const auto t0 = std::chrono::steady_clock::now();
        for (auto& slot : slots) render_frame(*slot, run.pose, true);
        if (turning) observe_turn(slots);
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        std::fprintf(stderr, "\rtradeoff: round %d/%d (%zu settings, %.1f s)   ", round + 1, run.frames, slots.size(), s);
    }
    std::fprintf(stderr, "\n");
    if (turning) return antialiasing_results(slots, hmd);
    // The pose is fixed, so the last frame's images are every frame's images.
    const StereoImages reference = slots.front()->renderer->read_back();
    const EyeWeights density = lens_density_weights(hmd, reference);
    const EyeWeights unweighting = run.knob == TradeoffKnob::Foveation ? panel_unweighting(hmd) : EyeWeights{};
    std::vector<SettingMeasurement> results;
    for (auto& slot : slots) {
        summarise(*slot, run.knob);
        const StereoImages images = slot->renderer->read_back();
        if (run.knob == TradeoffKnob::Foveation) {
            slot->result.density_weighted_error = panel_error(reference, images);
            slot->result.error = panel_error(reference, images, unweighting);
        } else if (run.knob == TradeoffKnob::Resolution) {
            slot->result.error = slot->result.density_weighted_error = panel_error(reference, images);
        } else {
            slot->result.error = error_against(reference, images);
            slot->result.density_weighted_error = error_against(reference, images, density);
        }
        // Every knob's error on the native panel too: the one space the governor's curves
        // add errors in (runtime/governor_curves.hpp).
        slot->result.panel_error = run.knob == TradeoffKnob::Resolution ? slot->result.error : panel_error(reference, images);
        if (run.knob == TradeoffKnob::Shafts || run.knob == TradeoffKnob::Ao)
            slot->result.inter_eye = inter_eye_error(reference, images, eye_views(hmd, run.pose));
        if (run.knob == TradeoffKnob::Shafts)
            luminance_error_split(reference, images, slot->result.structured_rmse, slot->result.noise_rmse);
        if (run.knob == TradeoffKnob::Ao) {
            slot->result.hdr_rmse = slot->result.error.rmse;
            slot->result.error = obscurance_error(reference, images, slot->result);
        }
        slot->result.render_work_ms = render_work_ms(slot->result);
        results.push_back(slot->result);
        slot.reset();  // frees its images and shadow maps before the next read-back
    }
    return results;
}

nlohmann::json to_json(const SettingMeasurement& m, TradeoffKnob knob) {
    nlohmann::json j = {{"label", m.setting.label}, {"frame_ms", m.frame_ms}, {"cost_ms", m.cost_ms},
                        {"pass_gpu_ms", m.pass_gpu_ms}, {"rmse", m.error.rmse},
                        {"visible_fraction", m.error.visible_fraction}, {"pixels", m.error.pixels}};
    // JSON has no infinity: an image identical to the reference has "psnr_db": null.
    j["psnr_db"] = std::isfinite(m.error.psnr_db) ? nlohmann::json(m.error.psnr_db) : nlohmann::json(nullptr);
    const ImageError& w = m.density_weighted_error;
    const ImageError& panel = m.panel_error;
    j["panel"] = {{"rmse", panel.rmse},
                  {"psnr_db", std::isfinite(panel.psnr_db) ? nlohmann::json(panel.psnr_db) : nlohmann::json(nullptr)},
                  {"visible_fraction", panel.visible_fraction}};
    j["gpu_ms"] = m.gpu_ms;
    j["density_weighted"] = {{"rmse", w.rmse},
                             {"psnr_db", std::isfinite(w.psnr_db) ? nlohmann::json(w.psnr_db) : nlohmann::json(nullptr)},
                             {"visible_fraction", w.visible_fraction}};
    if (knob == TradeoffKnob::Shadows) {
        const LightShadow& s = m.setting.shadow;
        j["shadow"] = {{"cascades", s.cascades}, {"resolution", s.resolution}, {"pcf_radius", s.pcf_radius},
                       {"per_eye", m.setting.shadow_per_eye}};
    } else if (knob == TradeoffKnob::Bloom) {
        const BloomEffect& b = *m.setting.bloom;
        j["bloom"] = {{"taps", b.taps}, {"importance_sampled", b.importance_sampled}, {"sigma_deg", b.sigma_deg},
                      {"threshold", b.threshold}, {"strength", b.strength}};
    } else if (knob == TradeoffKnob::Dof) {
        const DofEffect& d = *m.setting.dof;
        j["dof"] = {{"samples", d.samples}, {"aperture_m", d.aperture_m},
                    {"focus_m", d.focus_auto ? nlohmann::json("auto") : nlohmann::json(d.focus_m)}};
    } else if (knob == TradeoffKnob::MotionBlur) {
        const MotionBlurEffect& b = *m.setting.motion_blur;
        j["motion_blur"] = {{"samples", b.samples}, {"exposure_s", b.exposure_s}, {"head_motion", b.head_motion},
                            {"turn_deg_per_s", kTradeoffTurnDegPerS}};
    } else if (knob == TradeoffKnob::Shafts) {
        const ShaftsEffect& f = *m.setting.shafts;
        const double forward = m.pass_gpu_ms.count("forward") ? m.pass_gpu_ms.at("forward") : 0.0;
        j["shafts"] = {{"samples", f.samples}, {"block", f.block}, {"pattern", pattern_name(f.pattern)},
                       {"scale", 1.0 / f.divisor}, {"samples_per_pixel", f.pattern == ShaftsPattern::Interleaved && f.samples >= f.block * f.block
                                                                                ? double(f.samples) / (f.block * f.block)
                                                                                : std::max(1, f.samples / (f.block * f.block))},
                       {"structured_rmse", m.structured_rmse}, {"noise_rmse", m.noise_rmse},
                       {"render_work_ms", m.render_work_ms},
                       {"cost_over_forward", forward > 0.0 ? m.cost_ms / forward : 0.0},
                       {"cost_over_render_work", m.render_work_ms > 0.0 ? m.cost_ms / m.render_work_ms : 0.0}};
        if (const auto& d = m.inter_eye)
            j["inter_eye"] = {{"rmse", d->rmse}, {"matched_pixels", d->matched}, {"geometry_pixels", d->geometry}};
    } else if (knob == TradeoffKnob::Ao) {
        const AoEffect& a = *m.setting.ao;
        const double forward = m.pass_gpu_ms.count("forward") ? m.pass_gpu_ms.at("forward") : 0.0;
        j["ao"] = {{"samples", a.samples}, {"block", a.block}, {"pattern", pattern_name(a.pattern)},
                   {"scale", 1.0 / a.divisor}, {"method", a.method == AoMethod::Raymarch ? "raymarch" : "containment"},
                   {"radius_m", a.radius_m}, {"alpha", a.alpha},
                   {"samples_per_pixel", std::max(1, a.samples / (a.block * a.block))},
                   {"structured_rmse", m.structured_rmse}, {"noise_rmse", m.noise_rmse},
                   {"render_work_ms", m.render_work_ms},
                   {"cost_over_forward", forward > 0.0 ? m.cost_ms / forward : 0.0},
                   {"cost_over_render_work", m.render_work_ms > 0.0 ? m.cost_ms / m.render_work_ms : 0.0},
                   {"hdr_rmse", m.hdr_rmse}};
        if (const auto& d = m.inter_eye)  // on the HDR images
            j["inter_eye"] = {{"rmse", d->rmse}, {"matched_pixels", d->matched}, {"geometry_pixels", d->geometry}};
    } else if (knob == TradeoffKnob::Resolution) {
        j["relative_scale"] = m.setting.relative_scale;
    } else if (knob == TradeoffKnob::Antialiasing) {
        const Antialiasing& a = *m.setting.antialiasing;
        j["antialiasing"] = {{"msaa", a.msaa}, {"specular", a.specular}, {"post", to_string(a.post)},
                             {"samples_per_pixel", m.setting.supersample * m.setting.supersample * a.msaa}};
        if (const auto& e = m.silhouette_error)
            j["silhouette"] = {{"rmse", e->rmse},
                               {"psnr_db", std::isfinite(e->psnr_db) ? nlohmann::json(e->psnr_db) : nlohmann::json(nullptr)},
                               {"visible_fraction", e->visible_fraction}, {"pixels", m.silhouette_pixels}};
        j["shimmer"] = {{"rms", m.shimmer_rms ? nlohmann::json(*m.shimmer_rms) : nlohmann::json(nullptr)},
                        {"still_pixels", m.shimmer_still_pixels}, {"pixels", m.shimmer_pixels},
                        {"turn_deg_per_s", kTradeoffShimmerTurnDegPerS}};
    } else if (knob == TradeoffKnob::Foveation) {
        j["relative_scale"] = m.setting.relative_scale;
        const auto& f = m.setting.foveation;
        j["foveation"] = f ? nlohmann::json{{"inset", f->inset}, {"periphery_scale", f->periphery_scale}, {"blend", f->blend}}
                           : nlohmann::json(nullptr);
    } else if (knob == TradeoffKnob::ShadingRate) {
        const float d = m.setting.per_vertex_beyond;
        j["per_vertex_beyond_m"] = std::isinf(d) ? nlohmann::json(nullptr) : nlohmann::json(d);
    } else {
        j["ibl"] = {{"prefilter_samples", m.setting.ibl.prefilter_samples},
                    {"irradiance_size", m.setting.ibl.irradiance_size},
                    {"prefilter_levels", m.setting.ibl.prefilter_levels}};
        j["precompute_ms"] = m.precompute_ms;
        j["precompute_cached"] = m.precompute_cached;
    }
    return j;
}

}  // namespace parallax
