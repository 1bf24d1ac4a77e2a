#pragma once
// URIs inside a glTF file: data URIs decoded here, relative paths resolved inside the
// glTF's own folder (never outside it), everything else (http:, file:, absolute paths)
// reported as not fetchable.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace parallax {

struct DataUri {
    std::string mime;
    std::vector<uint8_t> bytes;
};

bool is_data_uri(const std::string& uri);
// Throws InputError("<source>: <path>: ...") for malformed data URIs.
DataUri decode_data_uri(const std::string& uri, const std::string& source, const std::string& path);

// True for URIs with a scheme ("http:", "file:") or an absolute path: valid glTF, but
// nothing this loader fetches.
bool is_non_relative_uri(const std::string& uri);

// The file a relative URI names, percent-decoded, checked to stay inside `folder`
// (following symlinks). Throws InputError for escapes and malformed URIs.
std::filesystem::path resolve_relative_uri(const std::string& uri, const std::filesystem::path& folder,
                                           const std::string& source, const std::string& path);

}  // namespace parallax
