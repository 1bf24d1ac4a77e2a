#pragma once
// A headset: panels, optics, timing. Built-ins and JSON profile files (docs/formats.md).
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace parallax {

// OpenXR-style field of view, radians: angle_left < 0 < angle_right, angle_down < 0 < angle_up.
struct EyeFov {
    float angle_left = -0.8f;
    float angle_right = 0.8f;
    float angle_up = 0.8f;
    float angle_down = -0.8f;
};

struct LensDistortion {
    float k1 = 0.0f;
    float k2 = 0.0f;
    std::array<float, 3> chroma{1.0f, 1.0f, 1.0f};  // per-channel radial scale (R, G, B)
};

struct HmdProfile {
    std::string name;
    double refresh_hz = 90.0;
    std::array<uint32_t, 2> eye_resolution{1080, 1200};  // width, height per eye
    float ipd_m = 0.063f;
    std::array<EyeFov, 2> fov{};  // [0] left eye, [1] right eye
    LensDistortion distortion;
    double photon_latency_ms = 2.0;
};

// Parses a profile; `source` names the file in error messages. Throws InputError on
// unknown fields, missing required fields, wrong types and out-of-range values.
HmdProfile parse_hmd_profile(const nlohmann::json& json, const std::string& source);
HmdProfile load_hmd_profile(const std::filesystem::path& file);
nlohmann::json to_json(const HmdProfile& profile);

std::vector<std::string> builtin_hmd_names();
const char* default_hmd_name();
// A built-in name or a path to a profile file.
HmdProfile resolve_hmd(const std::string& name_or_path);

}  // namespace parallax
