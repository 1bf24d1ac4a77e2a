#pragma once
// Strict reading of user-written JSON (headset profiles, scene files): every value is
// checked for its type, every object for unknown and missing keys, and every failure
// throws InputError("<source>: <json path>: <problem>") so the user sees exactly which
// field is wrong. Header-only so that each asset library can use it without a new target.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "base/input_error.hpp"

namespace parallax::strict {

using nlohmann::json;

[[noreturn]] inline void fail(const std::string& source, const std::string& path,
                              const std::string& problem) {
    throw InputError(source + ": " + (path.empty() ? "" : path + ": ") + problem);
}

inline std::string member_path(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
}

inline std::string element_path(const std::string& path, size_t index) {
    return path + "[" + std::to_string(index) + "]";
}

// nlohmann treats bool as distinct from number, so `true` is never accepted as 1.
inline double number(const json& value, const std::string& source, const std::string& path) {
    if (!value.is_number()) fail(source, path, "expected a number");
    const double v = value.get<double>();
    if (!std::isfinite(v)) fail(source, path, "expected a finite number");
    return v;
}

inline double number_in(const json& value, const std::string& source, const std::string& path,
                        double lo, double hi) {
    const double v = number(value, source, path);
    if (v < lo || v > hi) {
        fail(source, path,
             "value " + json(v).dump() + " is out of range [" + json(lo).dump() + ", " +
                 json(hi).dump() + "]");
    }
    return v;
}

inline int64_t integer_in(const json& value, const std::string& source, const std::string& path,
                          int64_t lo, int64_t hi) {
    if (!value.is_number_integer() &&
        !(value.is_number_float() && std::floor(value.get<double>()) == value.get<double>())) {
        fail(source, path, "expected an integer");
    }
    const double v = value.get<double>();
    if (v < static_cast<double>(lo) || v > static_cast<double>(hi)) {
        fail(source, path,
             "value " + value.dump() + " is out of range [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]");
    }
    return static_cast<int64_t>(v);
}

inline const std::string& string(const json& value, const std::string& source,
                                 const std::string& path) {
    if (!value.is_string()) fail(source, path, "expected a string");
    return value.get_ref<const std::string&>();
}

inline bool boolean(const json& value, const std::string& source, const std::string& path) {
    if (!value.is_boolean()) fail(source, path, "expected true or false");
    return value.get<bool>();
}

inline const json& array(const json& value, const std::string& source, const std::string& path,
                         size_t exact_size = 0) {
    if (!value.is_array()) fail(source, path, "expected an array");
    if (exact_size != 0 && value.size() != exact_size) {
        fail(source, path, "expected an array of " + std::to_string(exact_size) + " elements");
    }
    return value;
}

// Deeper nesting than any glTF, scene file or headset profile needs (glTF's schema nests
// about 8 levels; free-form `extras` get the rest). nlohmann parses iteratively, but
// dump() and tinygltf's value conversion recurse, so a file of 100k '[' would overflow
// the stack further on: it is refused here, before anything is built.
inline constexpr size_t kMaxJsonDepth = 64;

// Nesting depth of JSON text, brackets inside strings not counted; invalid text is left to
// the parser (an unbalanced file may report less than its real depth, never more).
inline size_t json_nesting_depth(const std::string& text) {
    size_t depth = 0, deepest = 0;
    bool in_string = false, escaped = false;
    for (const char c : text) {
        if (in_string) {
            if (escaped) escaped = false;
            else if (c == '\\') escaped = true;
            else if (c == '"') in_string = false;
        } else if (c == '"') {
            in_string = true;
        } else if (c == '[' || c == '{') {
            deepest = std::max(deepest, ++depth);
        } else if ((c == ']' || c == '}') && depth > 0) {
            --depth;
        }
    }
    return deepest;
}

// Parses JSON text; a syntax error names the source and nlohmann's byte position.
inline json parse(const std::string& text, const std::string& source) {
    if (const size_t depth = json_nesting_depth(text); depth > kMaxJsonDepth) {
        fail(source, "", "invalid JSON: nested " + std::to_string(depth) + " levels deep (limit " +
                             std::to_string(kMaxJsonDepth) + ")");
    }
    try {
        return json::parse(text);
    } catch (const json::exception& e) {
        // parse_error, and out_of_range for a number too large for a double ("6e6666", found
        // by fuzzing: it escaped as an uncaught exception). e.what() is
        // "[json.exception.parse_error.101] parse error at line 1, ...".
        std::string what = e.what();
        const auto pos = what.find("] ");
        fail(source, "", "invalid JSON: " + (pos == std::string::npos ? what : what.substr(pos + 2)));
    }
}

// Reads the keys of one JSON object; `finish()` rejects whatever key nobody asked for,
// so a typo ("intensty") is an error instead of a silently ignored setting.
class Object {
public:
    Object(const json& value, std::string source, std::string path)
        : value_(value), source_(std::move(source)), path_(std::move(path)) {
        if (!value_.is_object()) fail(source_, path_, "expected an object");
    }

    const json* optional(const std::string& key) {
        known_.insert(key);
        const auto it = value_.find(key);
        return it == value_.end() ? nullptr : &*it;
    }

    const json& required(const std::string& key) {
        const json* v = optional(key);
        if (!v) fail(source_, path_, "missing required field \"" + key + "\"");
        return *v;
    }

    std::string path(const std::string& key) const { return member_path(path_, key); }
    const std::string& source() const { return source_; }
    bool has(const std::string& key) const { return value_.contains(key); }

    void finish() const {
        for (auto it = value_.begin(); it != value_.end(); ++it) {
            if (!known_.count(it.key())) fail(source_, path(it.key()), "unknown field");
        }
    }

private:
    const json& value_;
    std::string source_;
    std::string path_;
    std::set<std::string> known_;
};

}  // namespace parallax::strict
