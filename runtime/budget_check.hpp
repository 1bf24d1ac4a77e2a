#pragma once
// `parallax budget`'s judgement (docs/budget.md): what a case measured over its replays,
// each limit and each baseline comparison as one check, and the outputs CI reads — the
// report JSON (also the next run's baseline), JUnit XML (one test case per case × metric)
// and a Markdown table.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/budget_file.hpp"
#include "runtime/replay_session.hpp"

namespace parallax {

// One case over all its repeats.
struct CaseMeasurement {
    std::string name;
    size_t frames = 0;
    // Per-frame samples of the time-like metrics: "frame_time_ms", "pass_gpu_ms.<pass>",
    // "motion_to_photon_ms", "prediction_error_deg", "display_error_deg".
    std::map<std::string, std::vector<double>> samples;
    // Every metric a limit may name: percentiles of the samples ("frame_time_ms.p99"),
    // counts ("missed_frames") and counters ("counters.<pass>.<counter>": the largest
    // value of any frame, so it does not depend on how many frames ran).
    std::map<std::string, double> values;
    nlohmann::json info = nlohmann::json::object();  // scene, headset, mode, stereo, passes
    // With the case's "image_hashes": per displayed frame of the first repeat, the hash of
    // its panel images (panel_image_hash), and whether every repeat had the same ones.
    std::vector<uint64_t> image_hashes;
    bool image_hashes_repeat = true;
};

// FNV-1a over both eyes' panel images and their size: equal images, equal hashes.
uint64_t panel_image_hash(const StereoImages& images);

// `image_hashes`: per run, the panel_image_hash of each displayed frame (the case's
// "image_hashes"; empty otherwise).
CaseMeasurement measure_case(const BudgetCase& budget_case, const ReplaySession& session,
                             const std::vector<ReplayLoopRun>& runs,
                             const std::vector<std::vector<uint64_t>>& image_hashes = {});

// A stored report (`--report` or `--write-baseline` of an earlier run), per case.
struct BaselineCase {
    std::map<std::string, std::vector<double>> samples;
    std::map<std::string, double> counters;  // "counters.…" values
    std::optional<std::vector<uint64_t>> image_hashes;  // when the stored run hashed its images
};
struct Baseline {
    std::string source;
    std::map<std::string, BaselineCase> cases;
};
// InputError naming the file on anything it cannot read.
Baseline load_baseline(const std::filesystem::path& path);

enum class CheckStatus { Pass, Fail, Noted };  // Noted: over, but its kind is not enforced
const char* to_string(CheckStatus status);

struct Check {
    std::string case_name;
    std::string metric;  // a limit's metric, or "baseline.<metric>" for a comparison
    MetricKind kind = MetricKind::Times;
    double value = 0.0;
    std::optional<double> limit;
    std::optional<double> baseline;  // the baseline's median (samples) or value (counters)
    std::optional<SampleComparison> comparison;  // samples only
    std::string change;  // with a baseline: improved / same / regressed / too few samples
    bool enforced = true;
    CheckStatus status = CheckStatus::Pass;
    std::string message;  // one line: why it failed or what was noted
};

// One check per limit of every case, then (with a baseline) one per sample metric and
// counter both runs have. A limit naming a pass the case does not run is an InputError.
std::vector<Check> evaluate(const BudgetFile& file, const std::vector<CaseMeasurement>& cases,
                            const Baseline* baseline);
bool any_failed(const std::vector<Check>& checks);

nlohmann::json budget_report_json(const BudgetFile& file, const std::vector<CaseMeasurement>& cases,
                                  const std::vector<Check>& checks, const std::string& baseline_source);
std::string junit_xml(const std::vector<Check>& checks);
std::string markdown_table(const std::vector<Check>& checks);

}  // namespace parallax
