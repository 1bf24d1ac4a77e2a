#include "render/scene/gltf_uri.hpp"

#include <cctype>
#include <system_error>

#include "base/input_error.hpp"

namespace parallax {
namespace {

[[noreturn]] void fail(const std::string& source, const std::string& path, const std::string& problem) {
    throw InputError(source + ": " + path + ": " + problem);
}

int hex_value(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

std::optional<std::string> percent_decode(const std::string& text) {
    std::string out;
    out.reserve(text.size());
    for (size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '%') {
            out += text[i];
            continue;
        }
        if (i + 2 >= text.size()) return std::nullopt;
        const int hi = hex_value(text[i + 1]), lo = hex_value(text[i + 2]);
        if (hi < 0 || lo < 0) return std::nullopt;
        out += char(hi * 16 + lo);
        i += 2;
    }
    return out;
}

std::optional<std::vector<uint8_t>> base64_decode(const std::string& text) {
    static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    if (text.size() % 4 != 0) return std::nullopt;
    std::vector<uint8_t> out;
    out.reserve(text.size() / 4 * 3);
    uint32_t acc = 0;
    int bits = 0;
    size_t padding = 0;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '=') {
            // Padding only at the very end, at most two characters.
            if (i + 2 < text.size() || ++padding > 2) return std::nullopt;
            continue;
        }
        if (padding) return std::nullopt;
        const char* p = std::char_traits<char>::find(kAlphabet, 64, c);
        if (!p) return std::nullopt;
        acc = (acc << 6) | uint32_t(p - kAlphabet);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out.push_back(uint8_t((acc >> bits) & 0xFF));
        }
    }
    return out;
}

}  // namespace

bool is_data_uri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

DataUri decode_data_uri(const std::string& uri, const std::string& source, const std::string& path) {
    // data:[<mediatype>][;base64],<data>  (RFC 2397); media type parameters other than
    // base64 are not used by glTF and are rejected as malformed.
    const size_t comma = uri.find(',');
    if (comma == std::string::npos) fail(source, path, "invalid data URI (no ',')");
    std::string header = uri.substr(5, comma - 5);
    const std::string payload = uri.substr(comma + 1);
    bool base64 = false;
    const std::string suffix = ";base64";
    if (header.size() >= suffix.size() && header.compare(header.size() - suffix.size(), suffix.size(), suffix) == 0) {
        base64 = true;
        header.resize(header.size() - suffix.size());
    }
    if (header.find(';') != std::string::npos || header.find('=') != std::string::npos) {
        fail(source, path, "invalid data URI media type '" + header + "'");
    }
    DataUri out;
    out.mime = header;
    if (base64) {
        auto bytes = base64_decode(payload);
        if (!bytes) fail(source, path, "invalid base64 in data URI");
        out.bytes = std::move(*bytes);
    } else {
        auto text = percent_decode(payload);
        if (!text) fail(source, path, "invalid percent-encoding in data URI");
        out.bytes.assign(text->begin(), text->end());
    }
    return out;
}

bool is_non_relative_uri(const std::string& uri) {
    if (uri.empty()) return false;
    if (uri[0] == '/' || uri[0] == '\\') return true;
    // A scheme is ALPHA *( ALPHA / DIGIT / "+" / "-" / "." ) followed by ':' (RFC 3986).
    const size_t colon = uri.find(':');
    if (colon == std::string::npos || colon == 0) return false;
    for (size_t i = 0; i < colon; ++i) {
        const unsigned char c = uri[i];
        if (c == '/' || c == '?' || c == '#') return false;  // the ':' is inside a path
        if (!(std::isalnum(c) || c == '+' || c == '-' || c == '.')) return false;
    }
    return std::isalpha(static_cast<unsigned char>(uri[0])) != 0;
}

std::filesystem::path resolve_relative_uri(const std::string& uri, const std::filesystem::path& folder,
                                           const std::string& source, const std::string& path) {
    if (uri.empty()) fail(source, path, "empty URI");
    if (uri[0] == ':' ) fail(source, path, "invalid URI '" + uri + "' (empty scheme)");
    const size_t cut = uri.find_first_of("?#");
    auto decoded = percent_decode(uri.substr(0, cut));
    if (!decoded || decoded->empty()) fail(source, path, "invalid URI '" + uri + "'");
    if (decoded->find('\0') != std::string::npos) fail(source, path, "invalid URI '" + uri + "'");
    const std::filesystem::path relative(*decoded);
    std::error_code ec;
    const auto root = std::filesystem::weakly_canonical(folder, ec);
    const auto target = std::filesystem::weakly_canonical(folder / relative, ec);
    if (ec) fail(source, path, "cannot resolve URI '" + uri + "': " + ec.message());
    // Compare whole path components: "/a/bc" is not inside "/a/b".
    auto r = root.begin();
    auto t = target.begin();
    for (; r != root.end(); ++r, ++t) {
        if (t == target.end() || *r != *t) fail(source, path, "URI '" + uri + "' leaves the glTF file's folder");
    }
    if (!std::filesystem::exists(target, ec)) fail(source, path, "file not found: " + uri);
    return target;
}

}  // namespace parallax
