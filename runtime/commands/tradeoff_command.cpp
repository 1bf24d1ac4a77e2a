// parallax tradeoff: the cost/error curve of one quality knob (shadow maps or the IBL
// pre-filter) on one scene: JSON with cost and error per setting, and a PNG of the curve.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <memory>

#include "render/graph/render_graph.hpp"
#include "render/multiview_probe.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/device_setup.hpp"
#include "base/input_error.hpp"
#include "runtime/output_files.hpp"
#include "runtime/scene_setup.hpp"
#include "runtime/tradeoff.hpp"
#include "runtime/tradeoff_plot.hpp"
#include "runtime/antialiasing_error.hpp"
#include "runtime/governor_curves.hpp"
#include "runtime/pareto_knee.hpp"
#include "runtime/utc_date.hpp"
#include "runtime/shading_rate_knob.hpp"

namespace parallax {
namespace {

struct TradeoffFlags {
    std::string scene;
    std::string hmd;
    std::string knob;
    std::optional<std::string> pose;
    int frames = 5;
    float scale = 0.5f;
    int settings = 0;  // 0: the whole ladder; N: its N cheapest settings (quick runs, tests)
    std::string stereo = "auto";
    std::string json = "out/tradeoff.json";
    std::string plot;  // default: the JSON's name with .png
    std::string curve;  // the governor's curves file to put this knob's curve in; empty: none
    DeviceFlags device;
};

struct TradeoffResult {
    SettingMeasurement reference;
    std::vector<SettingMeasurement> settings;
    std::optional<SettingMeasurement> shared, per_eye;  // shadows: the sharing comparison
};

void check_flags(const TradeoffFlags& flags) {
    if (flags.frames < 1) throw InputError("--frames: expected at least 1");
    if (!(flags.scale > 0.0f && flags.scale <= 1.0f)) throw InputError("--scale: expected a value in (0, 1]");
    if (flags.settings < 0) throw InputError("--settings: expected 0 (all) or more");
    if (flags.json.empty()) throw InputError("--json: expected a file name");
    if (!flags.curve.empty()) {
        const TradeoffKnob knob = parse_tradeoff_knob(flags.knob);
        if (knob != TradeoffKnob::Resolution && knob != TradeoffKnob::ShadingRate)
            throw InputError("--curve: the governor has no " + flags.knob + " knob with a curve (resolution, shading_rate)");
        if (flags.settings != 0) throw InputError("--curve: needs every level of the ladder (no --settings)");
    }
}

// Reference first, then the ladder, then (shadows) the sharing comparison: both on the
// same setting and measured in the same rounds, so their ratio sees the same machine load.
std::vector<TradeoffSetting> settings_to_measure(TradeoffKnob knob, const Scene& scene, int count,
                                                const std::vector<uint32_t>& msaa_counts) {
    std::vector<TradeoffSetting> ladder = tradeoff_ladder(knob, scene, msaa_counts);
    if (count > 0 && size_t(count) < ladder.size()) ladder.resize(size_t(count));
    ladder.insert(ladder.begin(), tradeoff_reference(knob, scene));
    if (knob == TradeoffKnob::Shadows) {
        TradeoffSetting shared = sharing_comparison_setting(scene), per_eye = shared;
        shared.label += " shared";
        per_eye.label += " per-eye";
        per_eye.shadow_per_eye = true;
        ladder.push_back(shared);
        ladder.push_back(per_eye);
    }
    return ladder;
}

TradeoffResult split(TradeoffKnob knob, std::vector<SettingMeasurement> all) {
    TradeoffResult r;
    if (knob == TradeoffKnob::Shadows) {
        r.per_eye = all.back();
        all.pop_back();
        r.shared = all.back();
        all.pop_back();
    }
    r.reference = all.front();
    r.settings.assign(all.begin() + 1, all.end());
    return r;
}

nlohmann::json sharing_json(const SettingMeasurement& shared, const SettingMeasurement& per_eye) {
    const double a = shared.pass_gpu_ms.count("shadow") ? shared.pass_gpu_ms.at("shadow") : 0.0;
    const double b = per_eye.pass_gpu_ms.count("shadow") ? per_eye.pass_gpu_ms.at("shadow") : 0.0;
    return {{"shared", to_json(shared, TradeoffKnob::Shadows)},
            {"per_eye", to_json(per_eye, TradeoffKnob::Shadows)},
            {"shadow_ms_shared_over_per_eye", b > 0.0 ? a / b : 0.0},
            {"frame_ms_shared_over_per_eye", per_eye.frame_ms > 0.0 ? shared.frame_ms / per_eye.frame_ms : 0.0}};
}

const char* cost_metric(TradeoffKnob knob) {
    switch (knob) {
        case TradeoffKnob::Ibl: return "IBL precompute wall ms (no disk cache)";
        case TradeoffKnob::Bloom: return "median of bloom_bright + bloom_blur_x + bloom_blur_y GPU ms per frame";
        case TradeoffKnob::Dof: return "median of the dof pass's GPU ms per frame";
        case TradeoffKnob::MotionBlur:
            return "median of velocity + motion_blur GPU ms per frame (each after a frame with the head turned back)";
        case TradeoffKnob::Resolution: return "median of every pass's GPU ms per frame (the panel passes at native size)";
        case TradeoffKnob::Antialiasing:
            return "median of every pass's GPU ms per frame; cost_over_no_antialiasing: its ratio to the 1x setting "
                   "without specular AA or post filter, measured in the same rounds";
        case TradeoffKnob::Foveation:
            return "median of every pass's GPU ms per frame (both inset passes included; the panel passes at native size)";
        case TradeoffKnob::Shafts: return "median of shafts + shafts_sum_x + shafts_sum_y + shafts_apply GPU ms per frame";
        case TradeoffKnob::Ao:
            return "median of ao_depth + ao + ao_sum_x + ao_sum_y + ao_upsample GPU ms per frame; cost_over_forward and "
                   "cost_over_render_work: its ratio to the forward pass and to every pass at render resolution, same frames";
        case TradeoffKnob::Shadows:
        case TradeoffKnob::ShadingRate: break;
    }
    return "median of shadow + forward GPU ms per frame";
}

const char* error_images(TradeoffKnob knob) {
    if (knob == TradeoffKnob::Resolution || knob == TradeoffKnob::Foveation)
        return "both eyes' panel images (sRGB-decoded to linear RGB), native panel: render sizes differ";
    if (knob == TradeoffKnob::Ao)
        return "both eyes' obscurance 1 - A in [0, 1] (the image the forward pass reads), render resolution; "
               "rmse over every pixel, psnr at peak 1, visible: |error| > 0.02; hdr_rmse: the HDR image's";
    if (knob == TradeoffKnob::Antialiasing)
        return "both eyes' display images (after the post filter, sRGB-decoded to linear RGB), render resolution; the "
               "reference's 4x4 supersampled pixels averaged; the last frame of the slow turn";
    return "both eyes' HDR images (linear RGB), render resolution";
}

// Antialiasing: what the extra measures mean, and each setting's cost as a ratio to the
// frame without anti-aliasing (the ladder's first setting, measured in the same rounds).
void add_antialiasing_json(const TradeoffResult& r, nlohmann::json& report) {
    report["error_metric"]["silhouette"] = {
        {"pixels", "the pixels whose footprint in the reference's depth spans a distance step above 10%"},
        {"distance_step", kSilhouetteDistanceStep}};
    report["error_metric"]["shimmer"] = {
        {"what", "RMS over R, G, B of each frame-to-frame change of the slow turn, at the pixels where the reference's "
                 "luminance changes by less than still_luminance_change"},
        {"still_luminance_change", kStillLuminanceChange},
        {"turn_deg_per_s", kTradeoffShimmerTurnDegPerS}};
    if (r.settings.empty() || !(r.settings.front().cost_ms > 0.0)) return;
    const double base = r.settings.front().cost_ms;
    for (size_t i = 0; i < r.settings.size(); ++i)
        report["settings"][i]["cost_over_no_antialiasing"] = r.settings[i].cost_ms / base;
}

// Foveation: each foveated setting against the uniform-scale curve at the same cost (its
// density-weighted PSNR linearly interpolated between the two uniform points around that
// cost; null outside the uniform curve's range). The claim, point by point.
nlohmann::json same_cost_comparison(const TradeoffResult& r) {
    std::vector<const SettingMeasurement*> uniform;
    for (const SettingMeasurement& m : r.settings)
        if (!m.setting.foveation) uniform.push_back(&m);
    std::sort(uniform.begin(), uniform.end(), [](auto* a, auto* b) { return a->cost_ms < b->cost_ms; });
    nlohmann::json out = nlohmann::json::array();
    for (const SettingMeasurement& m : r.settings) {
        if (!m.setting.foveation) continue;
        nlohmann::json row{{"label", m.setting.label}, {"cost_ms", m.cost_ms},
                           {"density_weighted_psnr_db", m.density_weighted_error.psnr_db},
                           {"uniform_density_weighted_psnr_db", nullptr}, {"gain_db", nullptr}};
        for (size_t i = 0; i + 1 < uniform.size(); ++i) {
            const SettingMeasurement &a = *uniform[i], &b = *uniform[i + 1];
            if (m.cost_ms < a.cost_ms || m.cost_ms > b.cost_ms || b.cost_ms <= a.cost_ms) continue;
            const double t = (m.cost_ms - a.cost_ms) / (b.cost_ms - a.cost_ms);
            const double psnr = a.density_weighted_error.psnr_db + t * (b.density_weighted_error.psnr_db - a.density_weighted_error.psnr_db);
            row["uniform_density_weighted_psnr_db"] = psnr;
            row["gain_db"] = m.density_weighted_error.psnr_db - psnr;
            break;
        }
        out.push_back(row);
    }
    return out;
}

// The setting at the trade's knee (runtime/pareto_knee.hpp: cost against the error the
// settings report, RMSE): where a budget "at the knee" is judged. null without one.
nlohmann::json knee_json(const TradeoffResult& r) {
    std::vector<TradePoint> points;
    for (const SettingMeasurement& m : r.settings) points.push_back({m.cost_ms, m.error.rmse});
    const auto knee = pareto_knee(points);
    if (!knee) return nullptr;
    nlohmann::json front = nlohmann::json::array();
    for (size_t i : pareto_front(points)) front.push_back(r.settings[i].setting.label);
    auto setting = [&](const SettingMeasurement& m) {
        return nlohmann::json{
            {"label", m.setting.label}, {"cost_ms", m.cost_ms}, {"rmse", m.error.rmse},
            {"render_work_ms", m.render_work_ms},
            {"cost_over_render_work", m.render_work_ms > 0.0 ? nlohmann::json(m.cost_ms / m.render_work_ms) : nlohmann::json(nullptr)}};
    };
    // The settings as far below the chord as 80 % of the knee's: where noise may move it.
    nlohmann::json bend = nlohmann::json::array();
    for (size_t i : pareto_bend(points)) bend.push_back(setting(r.settings[i]));
    nlohmann::json j = setting(r.settings[*knee]);
    j["rule"] = "Kneedle on the Pareto front of (log cost_ms, log rmse), each normalised over the front";
    j["front"] = front;
    j["near_bend"] = bend;
    return j;
}

nlohmann::json report_json(const TradeoffResult& r, TradeoffKnob knob, const nlohmann::json& run) {
    nlohmann::json report = run;
    report["error_metric"] = {
        {"images", error_images(knob)},
        {"rmse", "over R, G, B of every pixel"},
        {"psnr_peak", kPsnrPeak},
        {"visible", {{"relative_luminance_error", kVisibleRelativeError}, {"luminance_floor", kVisibleLuminanceFloor}}}};
    report["cost_metric"] = cost_metric(knob);
    report["reference"] = to_json(r.reference, knob);
    report["settings"] = nlohmann::json::array();
    for (const SettingMeasurement& m : r.settings) report["settings"].push_back(to_json(m, knob));
    report["knee"] = knee_json(r);
    if (r.shared && r.per_eye) report["shadow_sharing"] = sharing_json(*r.shared, *r.per_eye);
    if (knob == TradeoffKnob::Antialiasing) add_antialiasing_json(r, report);
    if (knob == TradeoffKnob::Foveation) {
        report["error_metric"]["density_weighted"] = "every panel pixel once (the lens's density is already in the panel)";
        report["error_metric"]["unweighted"] =
            "each panel pixel weighed by the render pixels the lens gives it (1 / density): the error spread evenly over "
            "the eye image, the other knobs' plain HDR error";
        report["same_cost_comparison"] = same_cost_comparison(r);
    }
    return report;
}

// Bloom: one curve per tap scheme; antialiasing: one per MSAA count (the legend names each
// point's setting in full).
std::string series(const TradeoffSetting& s) {
    if (s.bloom) return s.bloom->importance_sampled ? "importance-sampled taps" : "uniform taps";
    if (s.antialiasing) return std::to_string(s.antialiasing->msaa) + "x MSAA";
    if (s.shafts) return shafts_series(*s.shafts);
    if (s.ao) return ao_series(*s.ao);
    return "";
}

std::vector<CurvePoint> curve(const TradeoffResult& r, TradeoffKnob knob) {
    std::vector<CurvePoint> points;
    if (knob == TradeoffKnob::Foveation) {
        // Two curves on the density-weighted error: the uniform scales, then the foveated points
        // (by cost, so the line reads as a frontier).
        std::vector<const SettingMeasurement*> foveated;
        for (const SettingMeasurement& m : r.settings) {
            if (!std::isfinite(m.density_weighted_error.psnr_db)) continue;
            if (m.setting.foveation) foveated.push_back(&m);
            else points.push_back({m.setting.label, m.cost_ms, m.density_weighted_error.psnr_db, "uniform scale"});
        }
        std::sort(foveated.begin(), foveated.end(), [](auto* a, auto* b) { return a->cost_ms < b->cost_ms; });
        for (const SettingMeasurement* m : foveated)
            points.push_back({m->setting.label, m->cost_ms, m->density_weighted_error.psnr_db, "foveated (inset)"});
        return points;
    }
    // The reference's PSNR against itself is infinite: it is the curve's asymptote, not a point.
    for (const SettingMeasurement& m : r.settings)
        if (std::isfinite(m.error.psnr_db))
            // Bloom: one curve per tap scheme (the legend names each point's setting in full).
            points.push_back({m.setting.label, m.cost_ms, m.error.psnr_db, series(m.setting)});
    return points;
}

CurvePlotOptions plot_options(TradeoffKnob knob, const Scene& scene, float scale) {
    CurvePlotOptions o;
    char title[256];
    std::snprintf(title, sizeof title, "tradeoff %s: %s, scale %.2f (vs %s)", to_string(knob),
                  scene.name.c_str(), scale, tradeoff_reference(knob, scene).label.c_str());
    o.title = title;
    o.x_label = knob == TradeoffKnob::Ibl          ? "IBL precompute ms"
                : knob == TradeoffKnob::Bloom      ? "bloom passes GPU ms (median)"
                : knob == TradeoffKnob::Dof        ? "dof pass GPU ms (median)"
                : knob == TradeoffKnob::MotionBlur ? "velocity + motion_blur GPU ms (median)"
                : knob == TradeoffKnob::Resolution || knob == TradeoffKnob::Antialiasing || knob == TradeoffKnob::Foveation
                    ? "whole frame GPU ms (median)"
                : knob == TradeoffKnob::Shafts ? "shafts passes GPU ms (median, log scale)"
                : knob == TradeoffKnob::Ao     ? "ao passes GPU ms (median, log scale)"
                                               : "shadow + forward GPU ms (median)";
    // Their ladders' costs span two decades (¼ size at M = 8 to full size at N = 256).
    o.log_x = knob == TradeoffKnob::Shafts || knob == TradeoffKnob::Ao;
    o.y_label = knob == TradeoffKnob::Resolution     ? "PSNR dB (peak 1, native panel, both eyes)"
                : knob == TradeoffKnob::Antialiasing ? "PSNR dB (peak 1, display-linear, both eyes)"
                : knob == TradeoffKnob::Foveation    ? "density-weighted PSNR dB (native panel)"
                : knob == TradeoffKnob::Ao           ? "obscurance PSNR dB (peak 1, both eyes)"
                                                     : "PSNR dB (peak 1, HDR, both eyes)";
    return o;
}

void write_outputs(const TradeoffFlags& flags, const nlohmann::json& report, const std::vector<CurvePoint>& points,
                   const CurvePlotOptions& options) {
    const std::filesystem::path json = flags.json;
    std::filesystem::path plot = flags.plot;
    if (plot.empty()) plot = std::filesystem::path(json).replace_extension(".png");
    for (const auto& p : {json, plot})
        if (p.has_parent_path()) ensure_output_dir(p.parent_path());
    OutputFiles files;
    files.add(json, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    if (!points.empty())
        files.add(plot, [&](const std::filesystem::path& p) { write_curve_plot(p, points, options); });
    files.commit();
    std::printf("  %s\n  %s\n", json.c_str(), points.empty() ? "(no plot: every setting equals the reference)" : plot.c_str());
}

void print_table(const TradeoffResult& r) {
    std::printf("%-22s %10s %10s %10s %9s %8s\n", "setting", "cost ms", "frame ms", "rmse", "psnr dB", "visible");
    auto row = [](const SettingMeasurement& m) {
        std::printf("%-22s %10.2f %10.2f %10.6f %9.2f %8.4f\n", m.setting.label.c_str(), m.cost_ms, m.frame_ms,
                    m.error.rmse, m.error.psnr_db, m.error.visible_fraction);
    };
    row(r.reference);
    for (const SettingMeasurement& m : r.settings) row(m);
    if (r.shared && r.per_eye) {
        row(*r.shared);
        row(*r.per_eye);
    }
    if (!r.reference.setting.antialiasing) return;
    std::printf("\n%-26s %14s %12s\n", "setting", "silhouette rmse", "shimmer rms");
    for (const SettingMeasurement& m : r.settings)
        std::printf("%-26s %14.6f %12.6f\n", m.setting.label.c_str(), m.silhouette_error ? m.silhouette_error->rmse : 0.0,
                    m.shimmer_rms.value_or(0.0));
}

// The governor's curve of the knob just measured: its levels dearest first (level 0 the
// reference), each level's whole-frame GPU time over level 0's — measured in the same
// rounds — and its native-panel error.
GovernorCurve governor_curve(const TradeoffResult& r, TradeoffKnob knob, const std::string& device, int frames) {
    std::vector<const SettingMeasurement*> levels{&r.reference};
    if (knob == TradeoffKnob::Resolution) {
        for (auto it = r.settings.rbegin(); it != r.settings.rend(); ++it) levels.push_back(&*it);
    } else {
        for (size_t l = 1; l < ShadingRateKnob::kPerVertexBeyond.size(); ++l)
            for (const SettingMeasurement& m : r.settings)
                if (m.setting.per_vertex_beyond == ShadingRateKnob::kPerVertexBeyond[l]) levels.push_back(&m);
    }
    GovernorCurve curve;
    for (const SettingMeasurement* m : levels) {
        const bool full = m == &r.reference;
        curve.levels.push_back(m->setting.label);
        curve.cost.push_back(full ? 1.0 : m->gpu_ms / r.reference.gpu_ms);
        curve.error.push_back(full ? 0.0 : m->panel_error.rmse);
    }
    curve.measured = "parallax tradeoff --knob " + std::string(to_string(knob)) + " on " + device + ", " +
                     std::to_string(frames) + " frames per level, " + utc_date();
    return curve;
}

void write_curve(const TradeoffFlags& flags, const TradeoffResult& result, TradeoffKnob knob, const HmdProfile& hmd,
                 const Scene& scene, const std::string& device) {
    if (!(result.reference.gpu_ms > 0.0)) throw InputError("--curve: the device reported no GPU time");
    const GovernorCurves identity{curves_scene_name(flags.scene, scene.name), hmd.name, flags.scale, {}};
    const std::string name = knob == TradeoffKnob::Resolution ? "resolution" : "shading_rate";
    save_governor_curves(flags.curve, merge_governor_curve(flags.curve, identity, name,
                                                           governor_curve(result, knob, device, flags.frames)));
    std::printf("  %s (%s)\n", flags.curve.c_str(), name.c_str());
}

void run_tradeoff(const TradeoffFlags& flags) {
    check_flags(flags);
    const TradeoffKnob knob = parse_tradeoff_knob(flags.knob);
    const StereoChoice stereo_choice = parse_stereo_choice(flags.stereo);
    HmdProfile hmd = resolve_hmd(flags.hmd.empty() ? default_hmd_name() : flags.hmd);
    if (knob == TradeoffKnob::Foveation) {
        // The inset is in whole eye pixels at the eye resolution, which no render scale
        // shrinks: the knob measures the headset with its eye images (and panel) at --scale,
        // every setting rendered at that full resolution.
        for (uint32_t& v : hmd.eye_resolution) v = std::max(1u, uint32_t(std::lround(v * flags.scale)));
    }
    Scene scene = load_scene_or_default(flags.scene);
    light_if_unlit(scene, flags.scene);
    require_knob_target(knob, scene);
    TradeoffRun run;
    run.knob = knob;
    run.pose = initial_pose(scene, hmd, flags.scene, flags.pose);
    run.scale = knob == TradeoffKnob::Foveation ? 1.0f : flags.scale;
    run.frames = flags.frames;

    vk::VulkanContext ctx(context_options(flags.device));
    const StereoDecision stereo = decide_stereo_mode(ctx, stereo_choice);
    run.stereo = stereo.mode;
    const TradeoffResult result =
        split(knob, measure_settings(ctx, hmd, scene, run,
                                     settings_to_measure(knob, scene, flags.settings, supported_sample_counts(ctx))));
    require_silent_validation(ctx);

    const glm::dvec3& p = run.pose.position;
    const glm::dquat& q = run.pose.orientation;
    const nlohmann::json info = {
        {"knob", to_string(knob)}, {"scene", scene.name}, {"hmd", hmd.name}, {"device", ctx.device_name()},
        {"stereo", to_string(stereo.mode)}, {"resolution_scale", flags.scale}, {"frames_per_setting", flags.frames},
        {"render_resolution", {std::lround(hmd.eye_resolution[0] * run.scale), std::lround(hmd.eye_resolution[1] * run.scale)}},
        {"pose", {p.x, p.y, p.z, q.x, q.y, q.z, q.w}}};
    print_table(result);
    write_outputs(flags, report_json(result, knob, info), curve(result, knob), plot_options(knob, scene, flags.scale));
    if (!flags.curve.empty()) write_curve(flags, result, knob, hmd, scene, ctx.device_name());
}

}  // namespace

void register_tradeoff_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<TradeoffFlags>();
    CLI::App* cmd = app.add_subcommand("tradeoff", "Cost and error of each setting of a quality knob, to JSON and a PNG curve");
    cmd->add_option("--scene", flags->scene, "Scene (default: the embedded scene)");
    cmd->add_option("--hmd", flags->hmd, "Headset profile (default: the default built-in)");
    cmd->add_option("--knob", flags->knob, "shadows (cascades, map size, PCF), ibl (pre-filter samples), shading_rate (per-vertex distance), bloom (taps, uniform vs importance-sampled), dof (gather samples), motion_blur (samples along the trail, of a head turn) resolution (the governor's render scales below --scale, compared at the native panel), antialiasing (each MSAA count the device has, specular AA, FXAA, against a 16-spp supersampled frame over a slow turn) foveation (inset x periphery scale against uniform scales, the eye images at --scale, density-weighted panel error) shafts (light-shaft samples, interleaving block, pattern, scale) or ao (ambient obscurance samples, interleaving block, pattern, scale, and the ray-march variant; obscurance error)")->required();
    cmd->add_option("--pose", flags->pose, "Head pose X,Y,Z,QX,QY,QZ,QW (default: framed on the scene)");
    cmd->add_option("--frames", flags->frames, "Measured frames per setting")->capture_default_str();
    cmd->add_option("--scale", flags->scale, "Render-resolution scale")->capture_default_str();
    cmd->add_option("--settings", flags->settings, "Only the N cheapest settings of the ladder (0: all)")->capture_default_str();
    cmd->add_option("--stereo", flags->stereo, "auto, multiview or two-pass")->capture_default_str();
    cmd->add_option("--json", flags->json, "Output JSON file")->capture_default_str();
    cmd->add_option("--plot", flags->plot, "Output PNG (default: the JSON file's name with .png)");
    cmd->add_option("--curve", flags->curve,
                    "Also put the knob's governor curve (per level: frame GPU cost over full quality, native-panel "
                    "RMSE) into this curves file for parallax replay --curves (resolution and shading_rate)");
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] {
        run_tradeoff(*flags);
        result.exit_code = 0;
    });
}

}  // namespace parallax
