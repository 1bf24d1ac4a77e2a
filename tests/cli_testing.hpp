#pragma once
// Running the real `parallax` binary as a user would, for the CLI tests: validation on
// (PARALLAX_VALIDATION=1, any message exits 1), stdout and stderr captured.
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace parallax::testing {

struct CliRun {
    int exit_code = -1;
    std::string out, err;
};

inline std::string slurp(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

// `args` are appended to the binary's path as shell words; output lands in `dir`, and so
// does the IBL cache (`dir`/cache: a test's own fresh folder, never ~/.cache).
inline CliRun run_parallax(const std::string& args, const std::filesystem::path& dir) {
    const auto out = dir / "stdout.txt", err = dir / "stderr.txt";
    const std::string command = "PARALLAX_VALIDATION=1 PARALLAX_CACHE_DIR='" + (dir / "cache").string() + "' '" +
                                std::string(PARALLAX_BINARY) + "' " + args + " >'" + out.string() + "' 2>'" +
                                err.string() + "'";
    const int status = std::system(command.c_str());
    CliRun run;
    run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    run.out = slurp(out);
    run.err = slurp(err);
    return run;
}

inline int line_count(const std::string& text) {
    int n = 0;
    for (char c : text) n += c == '\n';
    return n;
}

}  // namespace parallax::testing
