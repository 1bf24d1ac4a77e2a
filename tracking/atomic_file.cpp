#include "tracking/atomic_file.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "runtime/input_error.hpp"

namespace parallax {
namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
    throw InputError(path + ": cannot write: " + what);
}

}  // namespace

void write_file_atomic(const std::string& path, const std::string& content) {
    // The pid keeps two concurrent writers of the same target from sharing a temp file.
    const std::string tmp = path + ".tmp." + std::to_string(::getpid());
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) fail(path, std::strerror(errno));
    const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
    const bool flushed = std::fflush(f) == 0 && ::fsync(::fileno(f)) == 0;
    const int saved_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (!written || !flushed || !closed) {
        std::remove(tmp.c_str());
        fail(path, std::strerror(saved_errno));
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        const int e = errno;
        std::remove(tmp.c_str());
        fail(path, std::strerror(e));
    }
}

}  // namespace parallax
