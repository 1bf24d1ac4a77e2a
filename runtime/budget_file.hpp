#pragma once
// The budget file of `parallax budget` (docs/budget.md): cases (what to replay) and, per
// case, limits on times, missed frames, latency, pose error and work counters. Read
// strictly (base/strict_json.hpp): an unknown field, a wrong type or a value out of range
// is an InputError naming the file and the JSON path. Paths in it (scene, headset, trace)
// are relative to the file's folder.
#include <filesystem>
#include <set>
#include <string>
#include <vector>

#include "runtime/frame/mann_whitney.hpp"
#include "runtime/replay_session.hpp"

namespace parallax {

// What a limit is on; the file's "enforce" lists the kinds whose excesses fail the run,
// the others are noted in the outputs (times on a shared, noisy machine).
enum class MetricKind { Times, Frames, Latency, Errors, Counters };
const char* to_string(MetricKind kind);
// The kind of a metric name ("frame_time_ms.p99" → Times, "counters.forward.…" → Counters).
MetricKind kind_of_metric(const std::string& metric);

// Counter names: per pass (pipeline statistics) and per frame ("frame.…").
extern const std::vector<std::string> kPassCounterNames;
extern const std::vector<std::string> kFrameCounterNames;

struct MetricLimit {
    std::string metric;  // "frame_time_ms.p99", "pass_gpu_ms.forward.p50", "counters.frame.draw_calls", …
    double limit = 0.0;  // the value may be at most this
    std::string path;    // where in the file, for messages ("cases[0].limits.frame_time_ms.p99")
};

struct BudgetCase {
    std::string name;
    ReplaySpec spec;
    std::vector<MetricLimit> limits;
    std::string path;  // "cases[0]"
    // Offline only: hash every displayed frame's panel images (both eyes), compared with a
    // baseline's exactly: an image change shows up though no counter moves.
    bool image_hashes = false;
};

struct BudgetFile {
    std::string source;  // the path as given, for messages
    std::set<MetricKind> enforce;
    int repeats = 1;  // each case runs this often, the cases in turn (round-robin)
    ComparisonRule comparison;
    double counter_tolerance = 0.0;  // a counter within this fraction of its baseline is the same
    std::vector<BudgetCase> cases;
};

BudgetFile load_budget_file(const std::filesystem::path& path);

}  // namespace parallax
