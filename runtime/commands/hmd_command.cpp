// `parallax hmd list` and `parallax hmd show NAME|FILE`: what headsets the renderer knows,
// and the exact profile (after validation) it would use.
#include <cstdio>
#include <memory>
#include <string>

#include "render/hmd/hmd_profile.hpp"
#include "runtime/commands/command.hpp"

namespace parallax {
namespace {

void print_list() {
    for (const std::string& name : builtin_hmd_names()) {
        const HmdProfile p = resolve_hmd(name);
        std::printf("%-12s %5.0f Hz  %ux%u per eye%s\n", name.c_str(), p.refresh_hz,
                    p.eye_resolution[0], p.eye_resolution[1],
                    name == default_hmd_name() ? "  (default)" : "");
    }
}

}  // namespace

void register_hmd_command(CLI::App& app, CommandResult& result) {
    CLI::App* hmd = app.add_subcommand("hmd", "Headset profiles: list the built-ins, print one as JSON");
    hmd->require_subcommand(1);

    CLI::App* list = hmd->add_subcommand("list", "List the built-in headset profiles");
    list->callback([&result] {
        print_list();
        result.exit_code = 0;
    });

    // Owned by the callback so the option's storage lives as long as the command tree.
    auto profile = std::make_shared<std::string>();
    CLI::App* show = hmd->add_subcommand("show", "Print a built-in or a profile file as validated JSON");
    show->add_option("profile", *profile, "Built-in name or path to a profile .json")->required();
    show->callback([profile, &result] {
        std::printf("%s\n", to_json(resolve_hmd(*profile)).dump(2).c_str());
        result.exit_code = 0;
    });
}

}  // namespace parallax
