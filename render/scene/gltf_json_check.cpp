#include "render/scene/gltf_json_check.hpp"

#include <cmath>
#include <functional>
#include <set>

#include "base/input_error.hpp"

namespace parallax {
namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
// Values (count x components) of an accessor without bufferView, which holds no data of its
// own: 2^24 values are 128 MiB as the loader's doubles, 5.6 M vec3 vertices.
constexpr int64_t kMaxZeroFilledValues = int64_t(1) << 24;

size_t component_size(int64_t component_type) {
    switch (component_type) {
        case 5120: case 5121: return 1;
        case 5122: case 5123: return 2;
        case 5125: case 5126: return 4;
        default: return 0;
    }
}

size_t component_count(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4" || type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}

class Checker {
public:
    Checker(const json& root, std::string source) : root_(root), source_(std::move(source)) {}

    void run() {
        if (!root_.is_object()) fail("", "the root is not a JSON object");
        check_property(root_, "", false);
        check_asset();
        check_extensions_required();
        strings(root_, "extensionsUsed", "");
        for (const char* name : {"accessors", "animations", "buffers", "bufferViews", "cameras", "images",
                                 "materials", "meshes", "nodes", "samplers", "scenes", "skins", "textures"}) {
            check_array_of_objects(root_, name, "");
            each(name, [&](const json& o, const std::string& p) { check_property(o, p, true); });
        }
        each("cameras", [&](const json& c, const std::string& p) { check_camera(c, p); });
        each("skins", [&](const json& s, const std::string& p) { check_skin(s, p); });
        each("animations", [&](const json& a, const std::string& p) { check_animation(a, p); });
        each("buffers", [&](const json& b, const std::string& p) { check_buffer(b, p); });
        each("bufferViews", [&](const json& v, const std::string& p) { check_buffer_view(v, p); });
        each("accessors", [&](const json& a, const std::string& p) { check_accessor(a, p); });
        each("images", [&](const json& i, const std::string& p) { check_image(i, p); });
        each("samplers", [&](const json& s, const std::string& p) { check_sampler(s, p); });
        each("textures", [&](const json& t, const std::string& p) { check_texture(t, p); });
        each("materials", [&](const json& m, const std::string& p) { check_material(m, p); });
        each("meshes", [&](const json& m, const std::string& p) { check_mesh(m, p); });
        check_lights();
        each("nodes", [&](const json& n, const std::string& p) { check_node(n, p); });
        check_node_hierarchy();
        each("scenes", [&](const json& s, const std::string& p) { check_scene(s, p); });
        if (root_.contains("scene")) index(root_, "scene", "", "scenes", true);
    }

private:
    [[noreturn]] void fail(const std::string& pointer, const std::string& problem) const {
        throw InputError(source_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + problem);
    }

    size_t count(const char* array) const {
        const auto it = root_.find(array);
        return it == root_.end() ? 0 : it->size();
    }

    void each(const char* array, const std::function<void(const json&, const std::string&)>& f) {
        const auto it = root_.find(array);
        if (it == root_.end()) return;
        for (size_t i = 0; i < it->size(); ++i) f((*it)[i], "/" + std::string(array) + "/" + std::to_string(i));
    }

    void check_array_of_objects(const json& parent, const char* key, const std::string& path) {
        const auto it = parent.find(key);
        if (it == parent.end()) return;
        const std::string p = path + "/" + key;
        if (!it->is_array()) fail(p, "expected an array");
        if (it->empty()) fail(p, "array must not be empty");
        for (size_t i = 0; i < it->size(); ++i) {
            if (!(*it)[i].is_object()) fail(p + "/" + std::to_string(i), "expected an object");
        }
    }

    // An optional (or required) integer in [lo, hi]; returns `fallback` when absent.
    int64_t integer(const json& o, const char* key, const std::string& path, int64_t lo, int64_t hi,
                    bool required, int64_t fallback = -1) const {
        const auto it = o.find(key);
        const std::string p = path + "/" + key;
        if (it == o.end()) {
            if (required) fail(path, "property '" + std::string(key) + "' must be defined");
            return fallback;
        }
        if (!it->is_number_integer() && !(it->is_number_float() && std::floor(it->get<double>()) == it->get<double>())) {
            fail(p, "expected an integer");
        }
        const double v = it->get<double>();
        if (v < double(lo) || v > double(hi)) fail(p, "value " + it->dump() + " is out of range");
        return int64_t(v);
    }

    int64_t index(const json& o, const char* key, const std::string& path, const char* target, bool required) const {
        const int64_t limit = int64_t(count(target)) - 1;
        const auto it = o.find(key);
        if (it != o.end() && limit < 0) fail(path + "/" + key, std::string("refers to ") + target + ", which is absent");
        return integer(o, key, path, 0, limit, required);
    }

    double number(const json& o, const char* key, const std::string& path, double lo, double hi, double fallback) const {
        const auto it = o.find(key);
        if (it == o.end()) return fallback;
        if (!it->is_number()) fail(path + "/" + key, "expected a number");
        const double v = it->get<double>();
        if (!(v >= lo && v <= hi)) fail(path + "/" + key, "value " + it->dump() + " is out of range");
        return v;
    }

    void numbers(const json& o, const char* key, const std::string& path, size_t n, double lo, double hi) const {
        const auto it = o.find(key);
        if (it == o.end()) return;
        const std::string p = path + "/" + key;
        if (!it->is_array() || it->size() != n) fail(p, "expected an array of " + std::to_string(n) + " numbers");
        for (size_t i = 0; i < n; ++i) {
            const json& v = (*it)[i];
            if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
                fail(p + "/" + std::to_string(i), "expected a number in range");
            }
        }
    }

    const std::string* string(const json& o, const char* key, const std::string& path, bool required) const {
        const auto it = o.find(key);
        if (it == o.end()) {
            if (required) fail(path, "property '" + std::string(key) + "' must be defined");
            return nullptr;
        }
        if (!it->is_string()) fail(path + "/" + key, "expected a string");
        return &it->get_ref<const std::string&>();
    }

    void boolean(const json& o, const char* key, const std::string& path) const {
        const auto it = o.find(key);
        if (it != o.end() && !it->is_boolean()) fail(path + "/" + key, "expected true or false");
    }

    const json* object(const json& o, const char* key, const std::string& path, bool required) const {
        const auto it = o.find(key);
        if (it == o.end()) {
            if (required) fail(path, "property '" + std::string(key) + "' must be defined");
            return nullptr;
        }
        if (!it->is_object()) fail(path + "/" + key, "expected an object");
        return &*it;
    }

    // What every glTF object may carry (glTFProperty, glTFChildOfRootProperty in the
    // schema): `extensions` is an object whose every value is an object; a child of the
    // root (an element of a top-level array, or a light) may have a string `name`.
    // `extras` may be any JSON value (glTF-Validator only notes a non-object one).
    void check_property(const json& o, const std::string& p, bool named) const {
        if (named) string(o, "name", p, false);
        if (const json* ext = object(o, "extensions", p, false)) {
            for (auto it = ext->begin(); it != ext->end(); ++it)
                if (!it->is_object()) fail(p + "/extensions/" + it.key(), "expected an object");
        }
    }

    // An optional (or required) object that is itself a glTFProperty.
    const json* sub_object(const json& o, const char* key, const std::string& path, bool required) const {
        const json* sub = object(o, key, path, required);
        if (sub) check_property(*sub, path + "/" + key, false);
        return sub;
    }

    // An optional array of strings.
    void strings(const json& o, const char* key, const std::string& path) const {
        const auto it = o.find(key);
        if (it == o.end()) return;
        const std::string p = path + "/" + key;
        if (!it->is_array()) fail(p, "expected an array");
        for (size_t i = 0; i < it->size(); ++i)
            if (!(*it)[i].is_string()) fail(p + "/" + std::to_string(i), "expected a string");
    }

    // An optional array of any length of finite numbers (morph target weights).
    void number_array(const json& o, const char* key, const std::string& path) const {
        const auto it = o.find(key);
        if (it == o.end()) return;
        const std::string p = path + "/" + key;
        if (!it->is_array() || it->empty()) fail(p, "expected a non-empty array of numbers");
        for (size_t i = 0; i < it->size(); ++i)
            if (!(*it)[i].is_number()) fail(p + "/" + std::to_string(i), "expected a number");
    }

    // A number that must be present.
    double required_number(const json& o, const char* key, const std::string& path, double lo, double hi) const {
        if (!o.contains(key)) fail(path, "property '" + std::string(key) + "' must be defined");
        return number(o, key, path, lo, hi, 0.0);
    }

    void check_asset() {
        const json* asset = sub_object(root_, "asset", "", true);
        for (const char* key : {"copyright", "generator", "minVersion"}) string(*asset, key, "/asset", false);
        const std::string* version = string(*asset, "version", "/asset", true);
        if (version->rfind("2.", 0) != 0) fail("/asset/version", "unsupported glTF version '" + *version + "'");
    }

    void check_extensions_required() {
        const auto it = root_.find("extensionsRequired");
        if (it == root_.end()) return;
        if (!it->is_array()) fail("/extensionsRequired", "expected an array");
        for (size_t i = 0; i < it->size(); ++i) {
            const json& e = (*it)[i];
            if (!e.is_string()) fail("/extensionsRequired/" + std::to_string(i), "expected a string");
            if (e != "KHR_lights_punctual") {
                fail("/extensionsRequired/" + std::to_string(i), "unsupported required extension " + e.dump());
            }
        }
    }

    void check_buffer(const json& b, const std::string& p) {
        integer(b, "byteLength", p, 1, int64_t(1) << 40, true);
        string(b, "uri", p, false);
    }

    void check_buffer_view(const json& v, const std::string& p) {
        const int64_t buffer = index(v, "buffer", p, "buffers", true);
        const int64_t length = integer(v, "byteLength", p, 1, int64_t(1) << 40, true);
        const int64_t offset = integer(v, "byteOffset", p, 0, int64_t(1) << 40, false, 0);
        const int64_t stride = integer(v, "byteStride", p, 4, 252, false, 0);
        if (stride % 4 != 0) fail(p + "/byteStride", "must be a multiple of 4");
        const int64_t target = integer(v, "target", p, 0, 1 << 20, false, 0);
        if (target != 0 && target != 34962 && target != 34963) fail(p + "/target", "invalid target");
        const int64_t buffer_length = root_["buffers"][size_t(buffer)]["byteLength"].get<int64_t>();
        if (offset + length > buffer_length) fail(p, "byte range exceeds buffer " + std::to_string(buffer) + "'s byteLength");
    }

    // Byte range [offset, offset + count elements) inside a buffer view, with alignment.
    void check_range(int64_t view, int64_t offset, int64_t count, size_t element, size_t component,
                     const std::string& p, bool allow_stride) {
        const json& v = root_["bufferViews"][size_t(view)];
        const int64_t stride = v.value("byteStride", int64_t(0));
        if (stride != 0 && !allow_stride) fail(p + "/bufferView", "only vertex data buffer views can have byteStride");
        const int64_t step = stride ? stride : int64_t(element);
        if (stride && stride < int64_t(element)) fail(p, "byteStride is smaller than an element");
        if (offset % int64_t(component) != 0) fail(p + "/byteOffset", "not aligned to the component size");
        const int64_t view_offset = v.value("byteOffset", int64_t(0));
        if ((view_offset + offset) % int64_t(component) != 0) fail(p, "data is not aligned to the component size");
        const int64_t end = offset + step * (count - 1) + int64_t(element);
        if (end > v["byteLength"].get<int64_t>()) fail(p, "accessor data exceeds its buffer view");
    }

    void check_accessor(const json& a, const std::string& p) {
        const int64_t ct = integer(a, "componentType", p, 0, 1 << 20, true);
        const size_t csize = component_size(ct);
        if (!csize) fail(p + "/componentType", "invalid component type " + std::to_string(ct));
        const std::string* type = string(a, "type", p, true);
        const size_t ncomp = component_count(*type);
        if (!ncomp) fail(p + "/type", "invalid type '" + *type + "'");
        const int64_t n = integer(a, "count", p, 1, int64_t(1) << 32, true);
        boolean(a, "normalized", p);
        if (a.value("normalized", false) && (ct == 5125 || ct == 5126)) fail(p + "/normalized", "only 8- and 16-bit integers can be normalized");
        numbers(a, "min", p, ncomp, -INFINITY, INFINITY);
        numbers(a, "max", p, ncomp, -INFINITY, INFINITY);
        const int64_t offset = integer(a, "byteOffset", p, 0, int64_t(1) << 40, false, 0);
        const int64_t view = index(a, "bufferView", p, "bufferViews", false);
        if (view >= 0) {
            check_range(view, offset, n, csize * ncomp, csize, p, true);
        } else if (a.contains("byteOffset")) {
            fail(p + "/byteOffset", "byteOffset without bufferView");
        } else if (n * int64_t(ncomp) > kMaxZeroFilledValues) {
            // No bufferView: the loader materialises count zeros before the sparse
            // substitution, so count alone would size the allocation (a memory bomb).
            fail(p + "/count", "accessor without bufferView has " + std::to_string(n) + " elements of " +
                                   std::to_string(ncomp) + " components (limit " +
                                   std::to_string(kMaxZeroFilledValues) + " values)");
        }
        if (const json* sparse = sub_object(a, "sparse", p, false)) check_sparse(*sparse, p + "/sparse", n, csize * ncomp, csize);
    }

    void check_sparse(const json& s, const std::string& p, int64_t accessor_count, size_t element, size_t csize) {
        const int64_t n = integer(s, "count", p, 1, int64_t(1) << 32, true);
        if (n > accessor_count) fail(p + "/count", "sparse accessor overrides more elements than the accessor has");
        const json* indices = sub_object(s, "indices", p, true);
        const std::string ip = p + "/indices";
        const int64_t iview = index(*indices, "bufferView", ip, "bufferViews", true);
        const int64_t ict = integer(*indices, "componentType", ip, 0, 1 << 20, true);
        if (ict != 5121 && ict != 5123 && ict != 5125) fail(ip + "/componentType", "invalid sparse index type");
        check_range(iview, integer(*indices, "byteOffset", ip, 0, int64_t(1) << 40, false, 0), n,
                    component_size(ict), component_size(ict), ip, false);
        const json* values = sub_object(s, "values", p, true);
        const std::string vp = p + "/values";
        const int64_t vview = index(*values, "bufferView", vp, "bufferViews", true);
        check_range(vview, integer(*values, "byteOffset", vp, 0, int64_t(1) << 40, false, 0), n, element, csize, vp, false);
    }

    void check_image(const json& i, const std::string& p) {
        const bool has_uri = string(i, "uri", p, false) != nullptr;
        const bool has_view = index(i, "bufferView", p, "bufferViews", false) >= 0;
        if (has_uri == has_view) fail(p, "exactly one of 'uri' and 'bufferView' must be defined");
        const std::string* mime = string(i, "mimeType", p, has_view);
        if (mime && *mime != "image/png" && *mime != "image/jpeg") fail(p + "/mimeType", "unsupported image type '" + *mime + "'");
        if (has_view && root_["bufferViews"][i["bufferView"].get<size_t>()].contains("byteStride")) {
            fail(p + "/bufferView", "an image buffer view cannot have byteStride");
        }
    }

    void check_sampler(const json& s, const std::string& p) {
        const int64_t mag = integer(s, "magFilter", p, 0, 1 << 20, false, 9729);
        if (mag != 9728 && mag != 9729) fail(p + "/magFilter", "invalid filter");
        const int64_t min = integer(s, "minFilter", p, 0, 1 << 20, false, 9729);
        if (min != 9728 && min != 9729 && (min < 9984 || min > 9987)) fail(p + "/minFilter", "invalid filter");
        for (const char* key : {"wrapS", "wrapT"}) {
            const int64_t w = integer(s, key, p, 0, 1 << 20, false, 10497);
            if (w != 33071 && w != 33648 && w != 10497) fail(p + "/" + key, "invalid wrap mode");
        }
    }

    void check_texture(const json& t, const std::string& p) {
        index(t, "sampler", p, "samplers", false);
        index(t, "source", p, "images", false);
    }

    void check_texture_info(const json& m, const char* key, const std::string& p) {
        const json* info = sub_object(m, key, p, false);
        if (!info) return;
        const std::string ip = p + "/" + key;
        index(*info, "index", ip, "textures", true);
        integer(*info, "texCoord", ip, 0, 1 << 16, false, 0);
        number(*info, "scale", ip, -INFINITY, INFINITY, 1.0);
        number(*info, "strength", ip, 0.0, 1.0, 1.0);
    }

    void check_material(const json& m, const std::string& p) {
        if (const json* pbr = sub_object(m, "pbrMetallicRoughness", p, false)) {
            const std::string pp = p + "/pbrMetallicRoughness";
            numbers(*pbr, "baseColorFactor", pp, 4, 0.0, 1.0);
            number(*pbr, "metallicFactor", pp, 0.0, 1.0, 1.0);
            number(*pbr, "roughnessFactor", pp, 0.0, 1.0, 1.0);
            check_texture_info(*pbr, "baseColorTexture", pp);
            check_texture_info(*pbr, "metallicRoughnessTexture", pp);
        }
        for (const char* key : {"normalTexture", "occlusionTexture", "emissiveTexture"}) check_texture_info(m, key, p);
        numbers(m, "emissiveFactor", p, 3, 0.0, 1.0);
        if (const std::string* mode = string(m, "alphaMode", p, false)) {
            if (*mode != "OPAQUE" && *mode != "MASK" && *mode != "BLEND") fail(p + "/alphaMode", "invalid alpha mode '" + *mode + "'");
        }
        number(m, "alphaCutoff", p, 0.0, INFINITY, 0.5);
        boolean(m, "doubleSided", p);
    }

    void check_attribute_accessor(int64_t accessor, const std::string& name, const std::string& p) {
        const json& a = root_["accessors"][size_t(accessor)];
        const std::string type = a["type"];
        const int64_t ct = a["componentType"];
        const bool normalized = a.value("normalized", false);
        auto expect = [&](bool ok, const char* what) {
            if (!ok) fail(p, name + " must be " + what);
        };
        if (name == "POSITION" || name == "NORMAL") expect(type == "VEC3" && ct == 5126, "VEC3 float");
        if (name == "TANGENT") expect(type == "VEC4" && ct == 5126, "VEC4 float");
        if (name.rfind("TEXCOORD_", 0) == 0) {
            expect(type == "VEC2" && (ct == 5126 || ((ct == 5121 || ct == 5123) && normalized)),
                   "VEC2 float or normalized unsigned byte/short");
        }
    }

    void check_primitive(const json& prim, const std::string& p) {
        check_property(prim, p, false);
        const json* attributes = object(prim, "attributes", p, true);
        if (attributes->empty()) fail(p + "/attributes", "must not be empty");
        int64_t vertex_count = -1;
        for (auto it = attributes->begin(); it != attributes->end(); ++it) {
            const std::string ap = p + "/attributes/" + it.key();
            const int64_t acc = index(*attributes, it.key().c_str(), p + "/attributes", "accessors", true);
            check_attribute_accessor(acc, it.key(), ap);
            const int64_t n = root_["accessors"][size_t(acc)]["count"];
            if (vertex_count >= 0 && n != vertex_count) fail(ap, "all attributes must have the same count");
            vertex_count = n;
        }
        const int64_t indices = index(prim, "indices", p, "accessors", false);
        if (indices >= 0) {
            const json& a = root_["accessors"][size_t(indices)];
            const int64_t ct = a["componentType"];
            if (a["type"] != "SCALAR" || (ct != 5121 && ct != 5123 && ct != 5125) || a.value("normalized", false)) {
                fail(p + "/indices", "indices must be SCALAR unsigned byte, short or int");
            }
            if (a.contains("bufferView") && root_["bufferViews"][a["bufferView"].get<size_t>()].contains("byteStride")) {
                fail(p + "/indices", "an index buffer view cannot have byteStride");
            }
        }
        index(prim, "material", p, "materials", false);
        integer(prim, "mode", p, 0, 6, false, 4);
        check_array_of_objects(prim, "targets", p);
    }

    void check_mesh(const json& m, const std::string& p) {
        check_array_of_objects(m, "primitives", p);
        if (!m.contains("primitives")) fail(p, "property 'primitives' must be defined");
        number_array(m, "weights", p);
        for (size_t i = 0; i < m["primitives"].size(); ++i) check_primitive(m["primitives"][i], p + "/primitives/" + std::to_string(i));
    }

    void check_lights() {
        const json* ext = object(root_, "extensions", "", false);
        if (!ext) return;
        const json* punctual = object(*ext, "KHR_lights_punctual", "/extensions", false);
        if (!punctual) return;
        const std::string base = "/extensions/KHR_lights_punctual";
        check_array_of_objects(*punctual, "lights", base);
        if (!punctual->contains("lights")) fail(base, "property 'lights' must be defined");
        light_count_ = (*punctual)["lights"].size();
        for (size_t i = 0; i < light_count_; ++i) {
            const json& l = (*punctual)["lights"][i];
            const std::string p = base + "/lights/" + std::to_string(i);
            check_property(l, p, true);
            const std::string* type = string(l, "type", p, true);
            if (*type != "directional" && *type != "point" && *type != "spot") fail(p + "/type", "invalid light type '" + *type + "'");
            numbers(l, "color", p, 3, 0.0, 1.0);
            number(l, "intensity", p, 0.0, INFINITY, 1.0);
            number(l, "range", p, 1e-30, INFINITY, 1.0);
            const json* spot = sub_object(l, "spot", p, *type == "spot");
            if (spot) {
                const double inner = number(*spot, "innerConeAngle", p + "/spot", 0.0, kPi / 2, 0.0);
                const double outer = number(*spot, "outerConeAngle", p + "/spot", 0.0, kPi / 2, kPi / 4);
                if (!(inner < outer)) fail(p + "/spot", "innerConeAngle must be less than outerConeAngle");
            }
        }
    }

    void check_node(const json& n, const std::string& p) {
        index(n, "mesh", p, "meshes", false);
        index(n, "camera", p, "cameras", false);
        index(n, "skin", p, "skins", false);
        numbers(n, "matrix", p, 16, -INFINITY, INFINITY);
        numbers(n, "translation", p, 3, -INFINITY, INFINITY);
        numbers(n, "rotation", p, 4, -1.0, 1.0);
        numbers(n, "scale", p, 3, -INFINITY, INFINITY);
        number_array(n, "weights", p);
        if (n.contains("matrix") && (n.contains("translation") || n.contains("rotation") || n.contains("scale"))) {
            fail(p, "a node cannot have both a matrix and TRS properties");
        }
        if (n.contains("rotation")) {
            double len2 = 0;
            for (const auto& c : n["rotation"]) len2 += c.get<double>() * c.get<double>();
            if (std::abs(std::sqrt(len2) - 1.0) > 1e-3) fail(p + "/rotation", "quaternion is not unit length");
        }
        if (n.contains("children")) {
            const json& c = n["children"];
            if (!c.is_array() || c.empty()) fail(p + "/children", "expected a non-empty array");
            for (size_t i = 0; i < c.size(); ++i) {
                if (!c[i].is_number_integer() || c[i].get<int64_t>() < 0 || c[i].get<size_t>() >= count("nodes")) {
                    fail(p + "/children/" + std::to_string(i), "invalid node index");
                }
            }
        }
        if (const json* ext = object(n, "extensions", p, false)) {
            if (const json* light = sub_object(*ext, "KHR_lights_punctual", p + "/extensions", false)) {
                const std::string lp = p + "/extensions/KHR_lights_punctual";
                integer(*light, "light", lp, 0, int64_t(light_count_) - 1, true);
            }
        }
    }

    // Cameras are not rendered (the head pose comes from --pose or the trace) but are
    // typed by the schema like everything else.
    void check_camera(const json& c, const std::string& p) {
        const std::string* type = string(c, "type", p, true);
        if (*type != "perspective" && *type != "orthographic") fail(p + "/type", "invalid camera type '" + *type + "'");
        if (const json* persp = sub_object(c, "perspective", p, *type == "perspective")) {
            const std::string pp = p + "/perspective";
            required_number(*persp, "yfov", pp, 1e-30, INFINITY);
            const double znear = required_number(*persp, "znear", pp, 1e-30, INFINITY);
            number(*persp, "aspectRatio", pp, 1e-30, INFINITY, 1.0);
            if (number(*persp, "zfar", pp, 1e-30, INFINITY, INFINITY) <= znear) fail(pp + "/zfar", "must be greater than znear");
        }
        if (const json* ortho = sub_object(c, "orthographic", p, *type == "orthographic")) {
            const std::string op = p + "/orthographic";
            for (const char* key : {"xmag", "ymag"}) required_number(*ortho, key, op, -INFINITY, INFINITY);
            const double znear = required_number(*ortho, "znear", op, 0.0, INFINITY);
            if (required_number(*ortho, "zfar", op, 1e-30, INFINITY) <= znear) fail(op + "/zfar", "must be greater than znear");
        }
    }

    // Skins are not applied (docs/scene.md) but their references are checked.
    void check_skin(const json& s, const std::string& p) {
        index(s, "inverseBindMatrices", p, "accessors", false);
        index(s, "skeleton", p, "nodes", false);
        const auto joints = s.find("joints");
        if (joints == s.end()) fail(p, "property 'joints' must be defined");
        if (!joints->is_array() || joints->empty()) fail(p + "/joints", "expected a non-empty array");
        for (size_t i = 0; i < joints->size(); ++i) {
            const json& j = (*joints)[i];
            if (!j.is_number_integer() || j.get<int64_t>() < 0 || j.get<size_t>() >= count("nodes"))
                fail(p + "/joints/" + std::to_string(i), "invalid node index");
        }
    }

    // Animations are not played (docs/scene.md) but are typed and their references checked.
    void check_animation(const json& a, const std::string& p) {
        for (const char* key : {"channels", "samplers"}) {
            check_array_of_objects(a, key, p);
            if (!a.contains(key)) fail(p, "property '" + std::string(key) + "' must be defined");
        }
        const json& channels = a["channels"];
        for (size_t i = 0; i < channels.size(); ++i) {
            const std::string cp = p + "/channels/" + std::to_string(i);
            check_property(channels[i], cp, false);
            integer(channels[i], "sampler", cp, 0, int64_t(a["samplers"].size()) - 1, true);
            const json* target = sub_object(channels[i], "target", cp, true);
            index(*target, "node", cp + "/target", "nodes", false);
            const std::string* path = string(*target, "path", cp + "/target", true);
            if (*path != "translation" && *path != "rotation" && *path != "scale" && *path != "weights")
                fail(cp + "/target/path", "invalid animation path '" + *path + "'");
        }
        const json& samplers = a["samplers"];
        for (size_t i = 0; i < samplers.size(); ++i) {
            const std::string sp = p + "/samplers/" + std::to_string(i);
            check_property(samplers[i], sp, false);
            index(samplers[i], "input", sp, "accessors", true);
            index(samplers[i], "output", sp, "accessors", true);
            if (const std::string* mode = string(samplers[i], "interpolation", sp, false)) {
                if (*mode != "LINEAR" && *mode != "STEP" && *mode != "CUBICSPLINE") fail(sp + "/interpolation", "invalid interpolation '" + *mode + "'");
            }
        }
    }

    // Every node has at most one parent and no node is its own ancestor, so flattening
    // the hierarchy terminates and visits each node once per scene root.
    void check_node_hierarchy() {
        const size_t n = count("nodes");
        std::vector<int> parent(n, -1);
        for (size_t i = 0; i < n; ++i) {
            const json& node = root_["nodes"][i];
            if (!node.contains("children")) continue;
            for (const auto& c : node["children"]) {
                const size_t child = c.get<size_t>();
                if (parent[child] != -1 || child == i) fail("/nodes/" + std::to_string(i) + "/children", "node " + std::to_string(child) + " has more than one parent");
                parent[child] = int(i);
            }
        }
        for (size_t i = 0; i < n; ++i) {
            size_t steps = 0;
            for (int p = parent[i]; p != -1; p = parent[size_t(p)]) {
                if (++steps > n) fail("/nodes/" + std::to_string(i), "node hierarchy has a cycle");
            }
        }
        parents_ = std::move(parent);
    }

    void check_scene(const json& s, const std::string& p) {
        if (!s.contains("nodes")) return;
        const json& nodes = s["nodes"];
        if (!nodes.is_array() || nodes.empty()) fail(p + "/nodes", "expected a non-empty array");
        std::set<int64_t> seen;
        for (size_t i = 0; i < nodes.size(); ++i) {
            const std::string np = p + "/nodes/" + std::to_string(i);
            if (!nodes[i].is_number_integer() || nodes[i].get<int64_t>() < 0 || nodes[i].get<size_t>() >= count("nodes")) {
                fail(np, "invalid node index");
            }
            const int64_t node = nodes[i];
            if (parents_[size_t(node)] != -1) fail(np, "scene roots must not have a parent");
            if (!seen.insert(node).second) fail(np, "duplicate root node");
        }
    }

    const json& root_;
    std::string source_;
    size_t light_count_ = 0;
    std::vector<int> parents_;
};

}  // namespace

void check_gltf_json(const json& root, const std::string& source) { Checker(root, source).run(); }

}  // namespace parallax
