#pragma once
// Whole-file writes that never leave a half-written file behind: the content goes to a
// temporary sibling and is renamed over the target (rename is atomic on POSIX).
#include <string>

namespace parallax {

// Throws InputError ("path: cannot write: reason") when the target cannot be written.
void write_file_atomic(const std::string& path, const std::string& content);

}  // namespace parallax
