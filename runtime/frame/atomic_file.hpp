#pragma once
// Output files appear whole or not at all: written next to the target and renamed over it,
// so a crash or a reader polling the file never sees half a report.
#include <filesystem>
#include <string_view>

namespace parallax {

// Throws InputError when the file cannot be created (the user named a bad path) and
// std::runtime_error when writing or renaming fails part way.
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);

}  // namespace parallax
