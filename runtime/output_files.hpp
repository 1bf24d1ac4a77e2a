#pragma once
// Output that appears whole or not at all: files are written under temporary names
// and renamed into place only after every one of them was written.
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace parallax {

class OutputFiles {
public:
    // `write(tmp_path)` writes one file; it lands at `final_path` on commit().
    void add(const std::filesystem::path& final_path, std::function<void(const std::filesystem::path&)> write);
    void commit();

private:
    struct Entry {
        std::filesystem::path final_path;
        std::function<void(const std::filesystem::path&)> write;
    };
    std::vector<Entry> entries_;
};

void write_json_file(const std::filesystem::path& file, const nlohmann::json& json);
// Creates the folder (and parents); InputError if it cannot.
void ensure_output_dir(const std::filesystem::path& dir);

}  // namespace parallax
