#pragma once
// Bad input from a user (file, flag, value). The CLI prints what() as one line and
// exits 2. The message names the file and the problem: "scene.json: lights[0].type: ...".
// Header-only and dependency-free so every subsystem can throw it.
#include <stdexcept>
#include <string>

namespace parallax {

class InputError : public std::runtime_error {
public:
    explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace parallax
