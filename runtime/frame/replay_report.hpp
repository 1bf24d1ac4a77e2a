#pragma once
// The replay report (issue 4's JSON shape): run description, percentile summaries computed
// from the per-frame records, governor changes, and the records themselves.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/cadence_lock.hpp"
#include "runtime/frame/frame_record.hpp"

namespace parallax {

// NaN when there are no values, which the JSON writes as null.
struct Percentiles {
    double p50 = 0.0;
    double p95 = 0.0;
    double p99 = 0.0;
    double max = 0.0;
};

// Linear interpolation between closest ranks (numpy's default); NaN values are ignored.
Percentiles percentiles(std::vector<double> values);

struct ReplaySummary {
    Percentiles frame_time_ms;
    int64_t missed_frames = 0;
    double missed_frame_pct = 0.0;
    Percentiles motion_to_photon_ms;  // display_ns - pose_sample_ns
    Percentiles prediction_error_deg;
    Percentiles display_error_deg;
    Percentiles timewarp_deg;  // the rotation each frame's timewarp applied

    // Cadence, over the refreshes from the first frame's vsync to the last one's
    // (inclusive): how many showed no new frame (a repeat of the previous image), and how
    // many of those a divisor lock does not explain (the previous frame was scheduled for
    // fewer refreshes than it was shown: an irregular repeat, judder). Zero without a period.
    int64_t refreshes = 0;
    int64_t refreshes_without_new_frame = 0;
    double refreshes_without_new_frame_pct = 0.0;
    int64_t irregular_repeats = 0;
    double irregular_repeat_pct = 0.0;
    // Frames shown for a different number of refreshes than the frame before them.
    int64_t cadence_changes = 0;
    std::map<int, int64_t> frames_per_divisor;  // divisor -> frames scheduled with it
};

// `refresh_period_ns` <= 0: the cadence figures stay zero.
ReplaySummary summarize(const std::vector<FrameRecord>& frames, int64_t refresh_period_ns = 0);

struct ReplayReport {
    std::string mode = "realtime";
    double refresh_hz = 0.0;
    double duration_s = 0.0;
    std::string hmd;
    std::string scene;
    std::string trace;
    std::vector<std::string> passes;
    int64_t refresh_period_ns = 0;  // 0: 1 / refresh_hz, rounded to ns (SimulatedDisplay's)
    std::vector<GovernorChange> governor;
    std::vector<CadenceChange> cadence;  // divisor-lock changes (realtime)
    std::vector<FrameRecord> frames;
    // Merged in at the top level: whatever a command adds (flags, machine, timewarp).
    nlohmann::json extra = nlohmann::json::object();
};

nlohmann::json to_json(const FrameRecord& frame);
int64_t refresh_period_ns(const ReplayReport& report);
nlohmann::json to_json(const ReplayReport& report);
// Atomic: a reader never sees a partial report.
void write_replay_report(const std::filesystem::path& path, const ReplayReport& report);

}  // namespace parallax
