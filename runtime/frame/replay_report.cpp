#include "runtime/frame/replay_report.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/atomic_file.hpp"

namespace parallax {
namespace {

// NaN stands for "unknown" in the records; JSON says that with null. (nlohmann would
// print NaN as null too, but only when dumped; an explicit null reads the same in memory.)
nlohmann::json number_or_null(double value) {
    return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

double quantile(const std::vector<double>& sorted, double q) {
    const double position = q * static_cast<double>(sorted.size() - 1);
    const size_t below = static_cast<size_t>(std::floor(position));
    const size_t above = std::min(below + 1, sorted.size() - 1);
    const double t = position - static_cast<double>(below);
    return sorted[below] + (sorted[above] - sorted[below]) * t;
}

template <typename Field>
Percentiles percentiles_of(const std::vector<FrameRecord>& frames, Field field) {
    std::vector<double> values;
    values.reserve(frames.size());
    for (const FrameRecord& frame : frames) values.push_back(field(frame));
    return percentiles(std::move(values));
}

nlohmann::json to_json(const Percentiles& p, bool full) {
    nlohmann::json json{{"p50", number_or_null(p.p50)}, {"p99", number_or_null(p.p99)}};
    if (full) {
        json["p95"] = number_or_null(p.p95);
        json["max"] = number_or_null(p.max);
    }
    return json;
}

}  // namespace

Percentiles percentiles(std::vector<double> values) {
    std::erase_if(values, [](double v) { return std::isnan(v); });
    if (values.empty()) {
        const double nan = std::numeric_limits<double>::quiet_NaN();
        return {nan, nan, nan, nan};
    }
    std::sort(values.begin(), values.end());
    return {quantile(values, 0.50), quantile(values, 0.95), quantile(values, 0.99), values.back()};
}

namespace {

void summarize_cadence(const std::vector<FrameRecord>& frames, int64_t period, ReplaySummary& summary) {
    for (const FrameRecord& f : frames) ++summary.frames_per_divisor[f.divisor];
    if (period <= 0 || frames.empty()) return;
    // Refreshes are counted on the grid of the frames' own vsyncs; rounding absorbs a
    // display whose grid was re-locked (parallax view) by a fraction of a period.
    auto refreshes_between = [period](int64_t a, int64_t b) {
        return std::max<int64_t>(0, std::llround(static_cast<double>(b - a) / static_cast<double>(period)));
    };
    summary.refreshes = refreshes_between(frames.front().vsync_ns, frames.back().vsync_ns) + 1;
    int64_t previous_interval = 0;
    for (size_t i = 1; i < frames.size(); ++i) {
        const int64_t interval = refreshes_between(frames[i - 1].vsync_ns, frames[i].vsync_ns);
        summary.refreshes_without_new_frame += std::max<int64_t>(0, interval - 1);
        summary.irregular_repeats += std::max<int64_t>(0, interval - std::max(frames[i - 1].divisor, 1));
        if (i > 1 && interval != previous_interval) ++summary.cadence_changes;
        previous_interval = interval;
    }
    const double refreshes = static_cast<double>(summary.refreshes);
    summary.refreshes_without_new_frame_pct = 100.0 * static_cast<double>(summary.refreshes_without_new_frame) / refreshes;
    summary.irregular_repeat_pct = 100.0 * static_cast<double>(summary.irregular_repeats) / refreshes;
}

}  // namespace

int64_t refresh_period_ns(const ReplayReport& report) {
    if (report.refresh_period_ns > 0) return report.refresh_period_ns;
    return report.refresh_hz > 0.0 && std::isfinite(report.refresh_hz) ? std::llround(1e9 / report.refresh_hz) : 0;
}

ReplaySummary summarize(const std::vector<FrameRecord>& frames, int64_t refresh_period_ns) {
    ReplaySummary summary;
    summarize_cadence(frames, refresh_period_ns, summary);
    summary.frame_time_ms = percentiles_of(frames, [](const FrameRecord& f) { return f.frame_ms; });
    summary.missed_frames = std::count_if(frames.begin(), frames.end(),
                                          [](const FrameRecord& f) { return f.missed; });
    summary.missed_frame_pct =
        frames.empty() ? 0.0
                       : 100.0 * static_cast<double>(summary.missed_frames) /
                             static_cast<double>(frames.size());
    summary.motion_to_photon_ms = percentiles_of(frames, [](const FrameRecord& f) {
        return static_cast<double>(f.display_ns - f.pose_sample_ns) * 1e-6;
    });
    summary.prediction_error_deg =
        percentiles_of(frames, [](const FrameRecord& f) { return f.prediction_error_deg; });
    summary.display_error_deg =
        percentiles_of(frames, [](const FrameRecord& f) { return f.display_error_deg; });
    summary.timewarp_deg = percentiles_of(frames, [](const FrameRecord& f) { return f.timewarp_deg; });
    return summary;
}

nlohmann::json to_json(const FrameRecord& f) {
    nlohmann::json json{{"index", f.index},
            {"wake_ns", f.wake_ns},
            {"pose_sample_ns", f.pose_sample_ns},
            {"predicted_display_ns", f.predicted_display_ns},
            {"display_ns", f.display_ns},
            {"cpu_ms", f.cpu_ms},
            {"gpu_ms", f.gpu_ms},
            {"missed", f.missed},
            {"divisor", f.divisor},
            {"quality_level", f.quality_level},
            {"resolution_scale", f.resolution_scale},
            {"frame_ms", f.frame_ms},
            {"margin_ms", f.margin_ms},
            {"ready_ns", f.ready_ns},
            {"vsync_ns", f.vsync_ns},
            {"prediction_error_deg", number_or_null(f.prediction_error_deg)},
            {"display_error_deg", number_or_null(f.display_error_deg)}};
    if (f.exposure)
        json["exposure"] = {{"frame_luminance", f.exposure->frame_luminance},
                            {"adapted_luminance", f.exposure->adapted_luminance}};
    return json;
}

nlohmann::json to_json(const ReplayReport& report) {
    const ReplaySummary summary = summarize(report.frames, refresh_period_ns(report));
    nlohmann::json json = nlohmann::json::object();
    json["mode"] = report.mode;
    json["refresh_hz"] = report.refresh_hz;
    json["frames"] = report.frames.size();
    json["duration_s"] = report.duration_s;
    json["hmd"] = report.hmd;
    json["scene"] = report.scene;
    json["trace"] = report.trace;
    json["frame_time_ms"] = to_json(summary.frame_time_ms, true);
    json["missed_frames"] = summary.missed_frames;
    json["missed_frame_pct"] = summary.missed_frame_pct;
    json["refreshes"] = summary.refreshes;
    json["refreshes_without_new_frame"] = summary.refreshes_without_new_frame;
    json["refreshes_without_new_frame_pct"] = summary.refreshes_without_new_frame_pct;
    json["irregular_repeats"] = summary.irregular_repeats;
    json["irregular_repeat_pct"] = summary.irregular_repeat_pct;
    json["cadence_changes"] = summary.cadence_changes;
    nlohmann::json per_divisor = nlohmann::json::object();
    for (const auto& [divisor, count] : summary.frames_per_divisor) per_divisor[std::to_string(divisor)] = count;
    json["frames_per_divisor"] = std::move(per_divisor);
    json["motion_to_photon_ms"] = to_json(summary.motion_to_photon_ms, false);
    json["prediction_error_deg"] = to_json(summary.prediction_error_deg, false);
    json["display_error_deg"] = to_json(summary.display_error_deg, false);
    json["passes"] = report.passes;
    nlohmann::json governor = nlohmann::json::array();
    for (const GovernorChange& change : report.governor) {
        governor.push_back({{"frame", change.frame},
                            {"level", change.level},
                            {"resolution_scale", change.resolution_scale},
                            {"reason", change.reason}});
        for (const auto& [knob, level] : change.knobs) governor.back()["knobs"][knob] = level;
    }
    json["governor"] = std::move(governor);
    nlohmann::json cadence = nlohmann::json::array();
    for (const CadenceChange& change : report.cadence)
        cadence.push_back({{"frame", change.frame}, {"divisor", change.divisor}, {"reason", change.reason}});
    json["cadence_lock"] = std::move(cadence);
    nlohmann::json per_frame = nlohmann::json::array();
    for (const FrameRecord& frame : report.frames) per_frame.push_back(to_json(frame));
    json["per_frame"] = std::move(per_frame);
    for (const auto& [key, value] : report.extra.items()) json[key] = value;
    return json;
}

void write_replay_report(const std::filesystem::path& path, const ReplayReport& report) {
    write_file_atomic(path, to_json(report).dump(2) + "\n");
}

}  // namespace parallax
