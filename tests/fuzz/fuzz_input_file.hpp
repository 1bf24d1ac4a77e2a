#pragma once
// The loaders take paths (they check size and type before reading), so the fuzzers hand
// them each input as a real file: one private folder per process, in /dev/shm when it
// exists (no disk I/O), removed at exit.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace parallax::fuzz {

class InputFolder {
public:
    InputFolder() {
        const std::filesystem::path shm = "/dev/shm";
        std::error_code ec;
        const auto base = std::filesystem::is_directory(shm, ec) ? shm : std::filesystem::temp_directory_path();
        std::string pattern = (base / "parallax-fuzz-XXXXXX").string();
        if (!mkdtemp(pattern.data())) std::abort();
        folder_ = pattern;
    }
    ~InputFolder() {
        std::error_code ec;
        std::filesystem::remove_all(folder_, ec);
    }
    InputFolder(const InputFolder&) = delete;
    InputFolder& operator=(const InputFolder&) = delete;

    const std::filesystem::path& path() const { return folder_; }

    // Writes `bytes` to <folder>/<name> (replacing it) and returns the path.
    std::filesystem::path write(const std::string& name, const uint8_t* bytes, size_t size) const {
        const auto file = folder_ / name;
        std::ofstream out(file, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(bytes), std::streamsize(size));
        if (!out) std::abort();  // the fuzzer's own failure, not the loader's
        return file;
    }

    void write(const std::string& name, const std::string& text) const {
        write(name, reinterpret_cast<const uint8_t*>(text.data()), text.size());
    }

private:
    std::filesystem::path folder_;
};

}  // namespace parallax::fuzz
