#pragma once
// The replay report (issue 4's JSON shape): run description, percentile summaries computed
// from the per-frame records, governor changes, and the records themselves.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/frame/budget_governor.hpp"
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
};

ReplaySummary summarize(const std::vector<FrameRecord>& frames);

struct ReplayReport {
    std::string mode = "realtime";
    double refresh_hz = 0.0;
    double duration_s = 0.0;
    std::string hmd;
    std::string scene;
    std::string trace;
    std::vector<std::string> passes;
    std::vector<GovernorChange> governor;
    std::vector<FrameRecord> frames;
    // Merged in at the top level: whatever a command adds (flags, machine, timewarp).
    nlohmann::json extra = nlohmann::json::object();
};

nlohmann::json to_json(const FrameRecord& frame);
nlohmann::json to_json(const ReplayReport& report);
// Atomic: a reader never sees a partial report.
void write_replay_report(const std::filesystem::path& path, const ReplayReport& report);

}  // namespace parallax
