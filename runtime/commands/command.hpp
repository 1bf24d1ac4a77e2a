#pragma once
// Each `parallax` subcommand lives in its own file under runtime/commands/ and exposes one
// register function. The callback runs the command and stores its exit code; errors are
// thrown (InputError -> exit 2, anything else -> exit 1) and reported by main().
#include <CLI/CLI.hpp>

namespace parallax {

struct CommandResult {
    int exit_code = 0;
};

void register_render_command(CLI::App& app, CommandResult& result);
void register_bench_command(CLI::App& app, CommandResult& result);
void register_tradeoff_command(CLI::App& app, CommandResult& result);
void register_hmd_command(CLI::App& app, CommandResult& result);
void register_scene_command(CLI::App& app, CommandResult& result);
void register_predict_command(CLI::App& app, CommandResult& result);
void register_trace_command(CLI::App& app, CommandResult& result);
void register_replay_command(CLI::App& app, CommandResult& result);
void register_view_command(CLI::App& app, CommandResult& result);
void register_budget_command(CLI::App& app, CommandResult& result);
// Plain `parallax`: a short realtime replay of the embedded defaults into out/replay/; the
// few replay flags it takes are options of the main app (`parallax --panel follow-scale`).
struct DefaultReplayOptions {
    std::string panel = "native";
    bool no_divisor_lock = false;
};
void register_default_replay_options(CLI::App& app, DefaultReplayOptions& options);
void run_default_replay(const DefaultReplayOptions& options, CommandResult& result);

}  // namespace parallax
