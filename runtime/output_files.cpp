#include "runtime/output_files.hpp"

#include <fstream>
#include <system_error>

#include "base/input_error.hpp"

namespace parallax {

void OutputFiles::add(const std::filesystem::path& final_path, std::function<void(const std::filesystem::path&)> write) {
    entries_.push_back({final_path, std::move(write)});
}

void OutputFiles::commit() {
    std::vector<std::filesystem::path> staged;
    try {
        for (const Entry& e : entries_) {
            std::filesystem::path tmp = e.final_path;
            tmp += ".partial";
            e.write(tmp);
            staged.push_back(tmp);
        }
    } catch (...) {
        std::error_code ignored;
        for (const auto& tmp : staged) std::filesystem::remove(tmp, ignored);
        throw;
    }
    for (size_t i = 0; i < entries_.size(); ++i) std::filesystem::rename(staged[i], entries_[i].final_path);
    entries_.clear();
}

void write_json_file(const std::filesystem::path& file, const nlohmann::json& json) {
    std::ofstream out(file);
    out << json.dump(2) << '\n';
    if (!out) throw InputError(file.string() + ": cannot write");
}

void ensure_output_dir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec || !std::filesystem::is_directory(dir))
        throw InputError(dir.string() + ": cannot create output folder (" + ec.message() + ")");
}

}  // namespace parallax
