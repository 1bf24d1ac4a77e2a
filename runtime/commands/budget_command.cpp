// parallax budget: frame-time budget tests for CI (docs/budget.md). Replays every case of
// a budget file (the replay machinery of `parallax replay`, runtime/replay_session.cpp)
// with work counters on, the cases in turn for each repeat so that a change of the
// machine's load touches them all alike, then checks each limit and, with --baseline,
// compares with a stored report: per-frame times by Mann–Whitney U plus a minimum
// effect, counters exactly or within the file's tolerance. Exit 0 within budget, 3 over
// budget or regressed, 2 bad input, 1 internal failure.
#include <cstdio>
#include <memory>
#include <optional>

#include "base/atomic_file.hpp"
#include "base/input_error.hpp"
#include "render/vk/vulkan_context.hpp"
#include "runtime/budget_check.hpp"
#include "runtime/budget_file.hpp"
#include "runtime/commands/command.hpp"
#include "runtime/device_setup.hpp"
#include "runtime/output_files.hpp"
#include "runtime/replay_session.hpp"

namespace parallax {
namespace {

constexpr int kExitOverBudget = 3;

struct BudgetFlags {
    std::string budget;
    std::string baseline;
    std::string report;
    std::string junit;
    std::string markdown;
    std::string write_baseline;
    bool quiet = false;
    DeviceFlags device;
};

// A case's own errors (a scene that does not load) are the budget file's: name both.
ReplayInputs load_case(const BudgetFile& file, const BudgetCase& c) {
    try {
        return load_replay_inputs(c.spec);
    } catch (const InputError& e) {
        throw InputError(file.source + ": " + c.path + " (" + c.name + "): " + e.what());
    }
}

void write_text(const std::filesystem::path& file, const std::string& text) {
    write_file_atomic(file, text);
}

int run_budget(const BudgetFlags& flags) {
    const BudgetFile file = load_budget_file(flags.budget);
    std::optional<Baseline> baseline;
    if (!flags.baseline.empty()) baseline = load_baseline(flags.baseline);

    std::vector<ReplayInputs> inputs;  // every case's files, read before the device starts
    for (const BudgetCase& c : file.cases) inputs.push_back(load_case(file, c));

    vk::VulkanContext ctx(context_options(flags.device));
    if (!ctx.pipeline_statistics())
        throw std::runtime_error(ctx.device_name() + " has no pipeline-statistics queries: no work counters");
    std::vector<std::unique_ptr<ReplaySession>> sessions;
    for (ReplayInputs& in : inputs) sessions.push_back(std::make_unique<ReplaySession>(ctx, std::move(in)));
    std::vector<std::vector<ReplayLoopRun>> runs(file.cases.size());
    std::vector<std::vector<std::vector<uint64_t>>> hashes(file.cases.size());  // case, repeat, frame
    for (int repeat = 0; repeat < file.repeats; ++repeat)
        for (size_t i = 0; i < sessions.size(); ++i) {
            ReplaySession::Hooks hooks;
            if (file.cases[i].image_hashes) {
                // Every displayed frame read back (an interval shorter than any refresh).
                std::vector<uint64_t>& frames = hashes[i].emplace_back();
                hooks.capture = [&frames](const CapturedFrame& frame) {
                    frames.push_back(panel_image_hash(frame.images));
                };
                hooks.capture_interval_ns = 1;
            }
            runs[i].push_back(sessions[i]->run(hooks));
            if (!flags.quiet)
                std::fprintf(stderr, "budget: repeat %d/%d, case %s: %zu frames\n", repeat + 1, file.repeats,
                             file.cases[i].name.c_str(), runs[i].back().result.frames.size());
        }
    require_silent_validation(ctx);

    std::vector<CaseMeasurement> measured;
    for (size_t i = 0; i < sessions.size(); ++i) measured.push_back(measure_case(file.cases[i], *sessions[i], runs[i], hashes[i]));
    const std::vector<Check> checks = evaluate(file, measured, baseline ? &*baseline : nullptr);
    const nlohmann::json report = budget_report_json(file, measured, checks, flags.baseline);
    const std::string table = markdown_table(checks);

    OutputFiles files;
    for (const std::string* out : {&flags.report, &flags.write_baseline, &flags.junit, &flags.markdown})
        if (const std::filesystem::path p(*out); !out->empty() && p.has_parent_path()) ensure_output_dir(p.parent_path());
    files.add(flags.report, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    if (!flags.write_baseline.empty())
        files.add(flags.write_baseline, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    if (!flags.junit.empty())
        files.add(flags.junit, [&](const std::filesystem::path& p) { write_text(p, junit_xml(checks)); });
    if (!flags.markdown.empty())
        files.add(flags.markdown, [&](const std::filesystem::path& p) { write_text(p, table); });
    files.commit();

    std::fputs(table.c_str(), stdout);
    size_t failed = 0, noted = 0;
    for (const Check& c : checks) {
        failed += c.status == CheckStatus::Fail ? 1 : 0;
        noted += c.status == CheckStatus::Noted ? 1 : 0;
    }
    std::printf("budget: %zu cases, %zu checks: %zu failed, %zu noted (not enforced) -> %s\n", file.cases.size(),
                checks.size(), failed, noted, failed ? "OVER BUDGET (exit 3)" : "within budget");
    return failed ? kExitOverBudget : 0;
}

}  // namespace

void register_budget_command(CLI::App& app, CommandResult& result) {
    auto flags = std::make_shared<BudgetFlags>();
    CLI::App* cmd = app.add_subcommand(
        "budget", "Frame-time budget tests for CI: replay a budget file's cases, check limits and a baseline");
    cmd->add_option("--budget", flags->budget, "Budget file .json (docs/budget.md)")->required();
    cmd->add_option("--baseline", flags->baseline, "A stored report to compare with (--report or --write-baseline of an earlier run)");
    cmd->add_option("--report", flags->report, "Report JSON file (also usable as a baseline)")->required();
    cmd->add_option("--junit", flags->junit, "Also write JUnit XML: one test case per case and metric");
    cmd->add_option("--markdown", flags->markdown, "Also write the Markdown table");
    cmd->add_option("--write-baseline", flags->write_baseline, "Also store this run as a baseline");
    cmd->add_flag("--quiet", flags->quiet, "No progress lines on stderr");
    add_device_flags(*cmd, flags->device);
    cmd->callback([flags, &result] { result.exit_code = run_budget(*flags); });
}

}  // namespace parallax
