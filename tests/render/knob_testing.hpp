#pragma once
// Shared by the governor-knob tests (effect_knobs_test.cpp, ibl_knob_test.cpp,
// shadow_knob_test.cpp): their scenes from replays/scenes/, the small headset, the head at
// eye height, and the check that a knob's level renders what a renderer built at it does.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/gtc/quaternion.hpp>

#include <gtest/gtest.h>

#include "render/scene/scene_loader.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {

// replays/scenes/`name`.
inline Scene scene_file(const char* name) {
    return load_scene(std::filesystem::path(PARALLAX_SOURCE_DIR) / "replays/scenes" / name);
}

// `size`² per eye, the knob tests' asymmetric fovs, no distortion.
inline HmdProfile knob_hmd(uint32_t size) {
    const EyeFov left{-0.8f, 0.6f, 0.7f, -0.7f}, right{-0.6f, 0.8f, 0.7f, -0.7f};
    return small_hmd(size, size, left, right);
}

// The head 1.6 m above the origin, turned by `look`.
inline Pose eye_height_pose(const glm::dquat& look = glm::dquat(1, 0, 0, 0)) {
    Pose pose;
    pose.position = {0.0, 1.6, 0.0};
    pose.orientation = look;
    return pose;
}

// One frame at eye_height_pose(`look`), displayed at 1 s: its panels.
inline StereoImages eye_height_frame(StereoRenderer& renderer, const glm::dquat& look = glm::dquat(1, 0, 0, 0)) {
    renderer.render(eye_height_pose(look), 1'000'000'000);
    return renderer.read_back();
}

// The eyes whose pixels can be judged in `mode`: both, but only the left in multiview where
// this device renders view 1 wrongly (multiview_view1_skip_reason).
inline std::vector<int> eyes_to_check(vk::VulkanContext& ctx, StereoMode mode) {
    const bool view1_wrong = mode == StereoMode::Multiview && multiview_view1_skip_reason(ctx);
    return view1_wrong ? std::vector<int>{0} : std::vector<int>{0, 1};
}

// A knob lowered from `start`: each of `eyes` of `lowered` is `expected` (a renderer built
// at that level) bit for bit and, where `changes_pixels`, not `start`.
inline void expect_rendered_as_built(const std::vector<int>& eyes, const StereoImages& start,
                                     const StereoImages& lowered, const StereoImages& expected,
                                     bool changes_pixels = true) {
    for (int eye : eyes) {
        EXPECT_EQ(max_channel_difference(expected.panel[eye], lowered.panel[eye]), 0) << "eye " << eye;
        if (changes_pixels) {
            EXPECT_GT(max_channel_difference(start.panel[eye], lowered.panel[eye]), 0) << "eye " << eye;
        }
    }
}

// The knob back at level 0: each of `eyes` of `raised` is `start` bit for bit.
inline void expect_back_at_start(const std::vector<int>& eyes, const StereoImages& start, const StereoImages& raised) {
    for (int eye : eyes) EXPECT_EQ(max_channel_difference(start.panel[eye], raised.panel[eye]), 0) << "eye " << eye;
}

}  // namespace parallax::testing
