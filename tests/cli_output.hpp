#pragma once
// What the CLI tests of the runtime share: a fresh output folder per test and a tiny
// headset profile (64x64 per eye), so a real run with validation on takes seconds.
// The including target defines PARALLAX_TEST_OUTPUT_DIR and links parallax_render.
#include <filesystem>
#include <fstream>
#include <string>

#include "render/hmd/hmd_profile.hpp"

namespace parallax::testing {

inline std::filesystem::path fresh_dir(const std::string& name) {
    const std::filesystem::path dir = std::filesystem::path(PARALLAX_TEST_OUTPUT_DIR) / name;
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
    return dir;
}

inline std::filesystem::path tiny_hmd_file(const std::filesystem::path& dir) {
    HmdProfile hmd;
    hmd.name = "tiny-64";
    hmd.refresh_hz = 90.0;
    hmd.eye_resolution = {64, 64};
    const std::filesystem::path file = dir / "tiny_hmd.json";
    std::ofstream(file) << to_json(hmd).dump(2);
    return file;
}

}  // namespace parallax::testing
