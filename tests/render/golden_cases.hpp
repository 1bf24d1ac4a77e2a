#pragma once
// The golden-image cases, shared by the test that compares against tests/golden/
// (golden_test.cpp) and the tool that rewrites them (golden_update.cpp, run by
// scripts/update-goldens.sh): both render exactly the same frames.
#include <filesystem>
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "render/vk/vulkan_context.hpp"

namespace parallax::testing {

struct GoldenCase {
    std::string name;                   // file stem in tests/golden/
    std::filesystem::path scene_file;   // empty: the embedded default scene
};

// The default scene and two Khronos sample models (from ../shared/data).
std::vector<GoldenCase> golden_cases();
const GoldenCase& golden_case(const std::string& name);

// tests/golden/<name>_<left|right>.png
std::filesystem::path golden_file(const std::string& name, int eye);
const char* eye_name(int eye);

// The case's panels on the default headset at one fifth of its panel (small files, same
// optics), two-pass (exact on every device, multiview_probe.hpp), from the initial pose.
StereoImages render_golden(vk::VulkanContext& ctx, const GoldenCase& golden);

}  // namespace parallax::testing
