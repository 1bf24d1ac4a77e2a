// parallax: stereo renderer for head-mounted displays. See README.md for the commands.
#include <cstdio>
#include <exception>

#include "runtime/commands/command.hpp"
#include "base/input_error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"Parallax: latency-aware stereo renderer for head-mounted displays"};
    app.require_subcommand(0, 1);
    parallax::CommandResult result;
    parallax::register_render_command(app, result);
    parallax::register_bench_command(app, result);
    parallax::register_tradeoff_command(app, result);
    parallax::register_hmd_command(app, result);
    parallax::register_scene_command(app, result);
    parallax::register_predict_command(app, result);
    parallax::register_trace_command(app, result);
    parallax::register_replay_command(app, result);
    parallax::register_view_command(app, result);
    parallax::register_budget_command(app, result);
    parallax::DefaultReplayOptions default_replay;
    parallax::register_default_replay_options(app, default_replay);
    try {
        app.parse(argc, argv);
        if (app.get_subcommands().empty()) parallax::run_default_replay(default_replay, result);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "parallax: %s\n", e.what());
        return 2;
    } catch (const parallax::InputError& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "parallax: error: %s\n", e.what());
        return 1;
    }
    return result.exit_code;
}
