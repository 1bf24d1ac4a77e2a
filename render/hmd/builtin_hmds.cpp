// The headsets that ship with Parallax. They are embedded as the same JSON a user would
// write and go through the same parser, so a built-in can never be a profile that a file
// could not express. Values approximate public specifications of real headsets (see
// docs/formats.md); they are stand-ins for testing, not vendor-supplied calibrations.
#include <filesystem>
#include <string_view>

#include "base/strict_json.hpp"
#include "render/hmd/hmd_profile.hpp"

namespace parallax {
namespace {

struct BuiltinHmd {
    const char* name;
    std::string_view json;
    double refresh_hz = 0.0;  // > 0: replaces the text's (a variant of the same headset)
};

// Rift DK2 class: one 1920x1080 OLED split in two, 75 Hz low-persistence.
constexpr std::string_view kDk2 = R"({
  "name": "dk2-75",
  "refresh_hz": 75,
  "eye_resolution": [960, 1080],
  "ipd_m": 0.064,
  "fov": {
    "left":  {"angle_left": -0.87, "angle_right": 0.76, "angle_up": 0.90, "angle_down": -0.90},
    "right": {"angle_left": -0.76, "angle_right": 0.87, "angle_up": 0.90, "angle_down": -0.90}
  },
  "distortion": {"k1": 0.30, "k2": 0.18, "chroma": [0.996, 1.0, 1.014]},
  "photon_latency_ms": 2.0
})";

// Vive class: two 1080x1200 panels at 90 Hz, about 110 degrees.
constexpr std::string_view kVive = R"({
  "name": "vive-90",
  "refresh_hz": 90,
  "eye_resolution": [1080, 1200],
  "ipd_m": 0.063,
  "fov": {
    "left":  {"angle_left": -0.90, "angle_right": 0.75, "angle_up": 0.85, "angle_down": -0.90},
    "right": {"angle_left": -0.75, "angle_right": 0.90, "angle_up": 0.85, "angle_down": -0.90}
  },
  "distortion": {"k1": 0.22, "k2": 0.24, "chroma": [0.994, 1.0, 1.012]},
  "photon_latency_ms": 2.0
})";

// Quest 2 class: 1832x1920 per eye, 72/90/120 Hz; angles as its OpenXR runtime reports them.
// One panel description; the 120 Hz built-in is the same headset with its refresh changed
// (resolve_hmd writes "name" and "refresh_hz" over the text's).
constexpr std::string_view kQuest = R"({
  "name": "quest2-90",
  "refresh_hz": 90,
  "eye_resolution": [1832, 1920],
  "ipd_m": 0.063,
  "fov": {
    "left":  {"angle_left": -0.942, "angle_right": 0.698, "angle_up": 0.768, "angle_down": -0.838},
    "right": {"angle_left": -0.698, "angle_right": 0.942, "angle_up": 0.768, "angle_down": -0.838}
  },
  "distortion": {"k1": 0.18, "k2": 0.10, "chroma": [0.996, 1.0, 1.008]},
  "photon_latency_ms": 1.0
})";

constexpr BuiltinHmd kBuiltins[] = {
    {"dk2-75", kDk2}, {"vive-90", kVive}, {"quest2-90", kQuest}, {"quest2-120", kQuest, 120.0}};

const BuiltinHmd* find_builtin(const std::string& name) {
    for (const auto& b : kBuiltins) {
        if (name == b.name) return &b;
    }
    return nullptr;
}

std::string builtin_list() {
    std::string list;
    for (const auto& b : kBuiltins) list += (list.empty() ? "" : ", ") + std::string(b.name);
    return list;
}

}  // namespace

std::vector<std::string> builtin_hmd_names() {
    std::vector<std::string> names;
    for (const auto& b : kBuiltins) names.emplace_back(b.name);
    return names;
}

const char* default_hmd_name() { return "vive-90"; }

HmdProfile resolve_hmd(const std::string& name_or_path) {
    if (const BuiltinHmd* b = find_builtin(name_or_path)) {
        const std::string source = std::string("built-in headset ") + b->name;
        strict::json profile = strict::parse(std::string(b->json), source);
        profile["name"] = b->name;
        if (b->refresh_hz > 0.0) profile["refresh_hz"] = b->refresh_hz;
        return parse_hmd_profile(profile, source);
    }
    std::error_code ec;
    if (!std::filesystem::exists(name_or_path, ec)) {
        throw InputError(name_or_path + ": not a built-in headset (" + builtin_list() +
                         ") and no such profile file");
    }
    return load_hmd_profile(name_or_path);
}

}  // namespace parallax
