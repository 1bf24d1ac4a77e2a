#pragma once
// Whole-file reads with a size cap: every asset loader reads user files through this, so a
// huge or special file (a FIFO, /dev/zero) cannot exhaust memory, and "not found" reads
// the same everywhere.
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#include "base/input_error.hpp"

namespace parallax {

// `source` is the name the error message starts with (usually the path as the user gave it).
inline std::vector<uint8_t> read_file_bytes(const std::filesystem::path& file, uint64_t max_bytes,
                                            const std::string& source) {
    std::error_code ec;
    const auto status = std::filesystem::status(file, ec);
    if (ec || !std::filesystem::exists(status)) throw InputError(source + ": file not found");
    if (!std::filesystem::is_regular_file(status)) throw InputError(source + ": not a regular file");
    const uint64_t size = std::filesystem::file_size(file, ec);
    if (ec) throw InputError(source + ": cannot read file size: " + ec.message());
    if (size > max_bytes) {
        throw InputError(source + ": file too large (" + std::to_string(size) + " bytes, limit " +
                         std::to_string(max_bytes) + ")");
    }
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(source + ": cannot open file");
    std::vector<uint8_t> bytes(static_cast<size_t>(size));
    if (size > 0 && !in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size))) {
        throw InputError(source + ": read error");
    }
    return bytes;
}

inline std::string read_file_text(const std::filesystem::path& file, uint64_t max_bytes,
                                  const std::string& source) {
    const auto bytes = read_file_bytes(file, max_bytes, source);
    return std::string(bytes.begin(), bytes.end());
}

}  // namespace parallax
