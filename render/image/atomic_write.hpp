#pragma once
// Writers produce "<file>.tmp" and rename it over the target only once it is complete, so
// a failure (disk full, an exception inside a codec) never leaves a half-written image.
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>

#include "runtime/input_error.hpp"

namespace parallax {

// `write` writes the whole file at the path it is given and throws or returns false on failure.
inline void write_atomically(const std::filesystem::path& file,
                             const std::function<bool(const std::filesystem::path&)>& write) {
    std::filesystem::path tmp = file;
    tmp += ".tmp";
    std::error_code ec;
    try {
        if (!write(tmp)) throw InputError(file.string() + ": cannot write file");
    } catch (...) {
        std::filesystem::remove(tmp, ec);
        throw;
    }
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(tmp, ec);
        throw InputError(file.string() + ": cannot write file: " + reason);
    }
}

}  // namespace parallax
