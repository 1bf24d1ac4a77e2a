#pragma once
// Paths written inside a user file (a scene file's "gltf", "environment.map") are relative
// to that file and must stay in its folder: no absolute paths, no "..", and no symlink
// that resolves outside. Keeps a scene folder self-contained and safe to load.
#include <filesystem>
#include <string>
#include <system_error>

#include "base/strict_json.hpp"

namespace parallax {

inline bool path_is_within(const std::filesystem::path& root, const std::filesystem::path& target) {
    auto t = target.begin();
    for (auto r = root.begin(); r != root.end(); ++r, ++t) {
        if (t == target.end() || *r != *t) return false;
    }
    return true;
}

// `source` and `json_path` name the file and field for error messages.
inline std::filesystem::path resolve_contained_path(const std::string& value, const std::filesystem::path& folder,
                                                    const std::string& source, const std::string& json_path) {
    namespace fs = std::filesystem;
    if (value.empty()) strict::fail(source, json_path, "empty path");
    const fs::path relative(value);
    if (relative.is_absolute() || relative.has_root_name() || relative.has_root_directory()) {
        strict::fail(source, json_path, "absolute paths are not allowed: " + value);
    }
    for (const auto& part : relative) {
        if (part == "..") strict::fail(source, json_path, "path leaves the scene file's folder: " + value);
    }
    std::error_code ec;
    const fs::path target = folder / relative;
    if (!fs::exists(target, ec)) strict::fail(source, json_path, "file not found: " + value);
    const fs::path real_root = fs::canonical(folder, ec);
    const fs::path real_target = fs::canonical(target, ec);
    if (ec || !path_is_within(real_root, real_target)) {
        strict::fail(source, json_path, "path leaves the scene file's folder (through a symlink): " + value);
    }
    return real_target;
}

}  // namespace parallax
