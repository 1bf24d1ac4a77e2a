#include "render/scene/gltf_resources.hpp"

#include <algorithm>
#include <cctype>

#include "base/file_bytes.hpp"
#include "render/scene/gltf_uri.hpp"
#include "base/input_error.hpp"

namespace parallax {
namespace {

using nlohmann::json;

constexpr uint64_t kMaxResourceBytes = uint64_t(1) << 31;

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return char(std::tolower(c)); });
    return s;
}

[[noreturn]] void fail(const std::string& source, const std::string& pointer, const std::string& problem) {
    throw InputError(source + ": " + pointer + ": " + problem);
}

class Preparer {
public:
    Preparer(json& root, std::filesystem::path folder, const std::optional<std::vector<uint8_t>>& bin,
             bool is_glb, std::string source)
        : root_(root), folder_(std::move(folder)), bin_(bin), is_glb_(is_glb), source_(std::move(source)) {}

    GltfResources run() {
        if (root_.contains("buffers")) {
            for (size_t i = 0; i < root_["buffers"].size(); ++i) prepare_buffer(i);
        }
        check_views_use_available_buffers();
        if (root_.contains("images")) {
            for (size_t i = 0; i < root_["images"].size(); ++i) prepare_image(i);
        }
        return std::move(out_);
    }

private:
    // The bytes of one buffer, or nullopt when the file legitimately leaves them to the
    // application (a GLB buffer other than the first without a URI, a remote URI).
    std::optional<std::vector<uint8_t>> fetch_buffer(size_t i, const json& b, const std::string& p) {
        if (!b.contains("uri")) {
            if (is_glb_ && i == 0) {
                if (!bin_) fail(source_, p, "buffer refers to the GLB BIN chunk, but the file has none");
                return *bin_;
            }
            return std::nullopt;
        }
        const std::string& uri = b["uri"].get_ref<const std::string&>();
        if (is_data_uri(uri)) {
            DataUri data = decode_data_uri(uri, source_, p + "/uri");
            const std::string mime = lower(data.mime);
            if (mime != "application/octet-stream" && mime != "application/gltf-buffer") {
                fail(source_, p + "/uri", "data URI media type must be application/octet-stream or application/gltf-buffer, not '" + data.mime + "'");
            }
            return std::move(data.bytes);
        }
        if (is_non_relative_uri(uri)) return std::nullopt;
        const auto file = resolve_relative_uri(uri, folder_, source_, p + "/uri");
        return read_file_bytes(file, kMaxResourceBytes, source_ + ": " + p + "/uri: " + uri);
    }

    void prepare_buffer(size_t i) {
        json& b = root_["buffers"][i];
        const std::string p = "/buffers/" + std::to_string(i);
        const size_t length = b["byteLength"].get<size_t>();
        auto bytes = fetch_buffer(i, b, p);
        const std::string name = "parallax-buffer-" + std::to_string(i) + ".bin";
        if (!bytes) {
            // Placeholder: tinygltf needs some data; bufferViews on it are rejected below.
            out_.buffer_available.push_back(false);
            out_.files[name] = {0};
            b["byteLength"] = 1;
        } else {
            if (bytes->size() < length) {
                fail(source_, p, "actual data length (" + std::to_string(bytes->size()) +
                                     ") is less than the declared byteLength (" + std::to_string(length) + ")");
            }
            bytes->resize(length);  // GLB padding and trailing bytes are not part of the buffer
            out_.buffer_available.push_back(true);
            out_.files[name] = std::move(*bytes);
        }
        b["uri"] = name;
    }

    void check_views_use_available_buffers() {
        if (!root_.contains("bufferViews")) return;
        for (size_t i = 0; i < root_["bufferViews"].size(); ++i) {
            const size_t buffer = root_["bufferViews"][i]["buffer"].get<size_t>();
            if (!out_.buffer_available[buffer]) {
                fail(source_, "/bufferViews/" + std::to_string(i),
                     "buffer " + std::to_string(buffer) + " has no data this loader can read (no GLB chunk, or a non-relative URI)");
            }
        }
    }

    void prepare_image(size_t i) {
        json& image = root_["images"][i];
        if (!image.contains("uri")) return;  // bufferView images are read from checked buffers
        const std::string p = "/images/" + std::to_string(i) + "/uri";
        const std::string& uri = image["uri"].get_ref<const std::string&>();
        std::vector<uint8_t> bytes;
        if (is_data_uri(uri)) {
            DataUri data = decode_data_uri(uri, source_, p);
            const std::string mime = lower(data.mime);
            if (mime != "image/png" && mime != "image/jpeg") fail(source_, p, "data URI media type must be image/png or image/jpeg");
            bytes = std::move(data.bytes);
        } else if (is_non_relative_uri(uri)) {
            fail(source_, p, "non-relative image URIs are not fetched: " + uri);
        } else {
            const auto file = resolve_relative_uri(uri, folder_, source_, p);
            bytes = read_file_bytes(file, kMaxResourceBytes, source_ + ": " + p + ": " + uri);
        }
        if (bytes.empty()) fail(source_, p, "image is empty");
        const std::string name = "parallax-image-" + std::to_string(i);
        out_.files[name] = std::move(bytes);
        image["uri"] = name;
    }

    json& root_;
    std::filesystem::path folder_;
    const std::optional<std::vector<uint8_t>>& bin_;
    bool is_glb_;
    std::string source_;
    GltfResources out_;
};

}  // namespace

GltfResources prepare_gltf_resources(json& root, const std::filesystem::path& folder,
                                     const std::optional<std::vector<uint8_t>>& glb_bin, bool is_glb,
                                     const std::string& source) {
    return Preparer(root, folder, glb_bin, is_glb, source).run();
}

}  // namespace parallax
