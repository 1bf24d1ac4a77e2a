#pragma once
// Files that appear whole or not at all: the writer fills "<file>.tmp.<pid>" and it is
// renamed over the target only once complete, so a failure (disk full, a codec throwing)
// never leaves a half-written file, and two processes writing one target never share a
// temporary. Header-only and dependency-free, like input_error.hpp, so every subsystem
// (tracking, images, reports) uses this one implementation.
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <string_view>
#include <system_error>

#include "base/input_error.hpp"

namespace parallax {

// `write(tmp)` writes the whole file at `tmp`; it returns false or throws on failure.
inline void write_atomically(const std::filesystem::path& file,
                             const std::function<bool(const std::filesystem::path&)>& write) {
    std::filesystem::path tmp = file;
    tmp += ".tmp." + std::to_string(::getpid());
    std::error_code ignored;
    try {
        if (!write(tmp)) throw InputError(file.string() + ": cannot write file");
    } catch (...) {
        std::filesystem::remove(tmp, ignored);
        throw;
    }
    std::error_code ec;
    std::filesystem::rename(tmp, file, ec);
    if (ec) {
        std::filesystem::remove(tmp, ignored);
        throw InputError(file.string() + ": cannot write file: " + ec.message());
    }
}

inline void write_file_atomic(const std::filesystem::path& file, std::string_view bytes) {
    write_atomically(file, [bytes](const std::filesystem::path& tmp) {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        out.flush();
        return static_cast<bool>(out);
    });
}

}  // namespace parallax
