// The inter-eye difference (runtime/inter_eye_difference.hpp) on a real stereo frame
// (lavapipe, validation on): the default scene's two eyes (clamped to display white),
// matched through depth, agree far better than the same images matched with the eyes' views swapped or with the right
// eye's image shifted by two pixels — the reprojection, not chance, finds the same surface.
#include <gtest/gtest.h>

#include <algorithm>

#include "render/scene/scene_loader.hpp"
#include "runtime/inter_eye_difference.hpp"
#include "runtime/scene_setup.hpp"
#include "tests/render/render_testing.hpp"

namespace parallax {
namespace {

class InterEyeTest : public testing::VulkanTest {};

TEST_F(InterEyeTest, TheEyesAgreeWhereDepthSaysTheySeeTheSameSurface) {
    const EyeFov left{-0.8f, 0.6f, 0.7f, -0.7f}, right{-0.6f, 0.8f, 0.7f, -0.7f};
    const HmdProfile hmd = testing::small_hmd(128, 128, left, right, 0.064f);
    const Scene scene = load_scene_or_default("");
    const Pose head = initial_pose(scene, hmd, "", std::nullopt);
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    options.depth_output = true;
    options.distortion = false;
    StereoImages images = testing::render_once(ctx(), hmd, scene, head, options);
    // Display range: the sun's highlights above white differ between the eyes by the most
    // (view-dependent), and would swamp what the match is tested on.
    for (auto& eye : images.hdr)
        for (float& v : eye) v = std::min(v, 1.0f);
    const auto eyes = eye_views(hmd, head);
    const uint32_t w = images.hdr_width, h = images.hdr_height;

    const InterEyeDifference same = inter_eye_difference(images.hdr, images.depth, w, h, eyes);
    ASSERT_GT(same.geometry, size_t(w) * h / 4);
    EXPECT_GT(same.matched, same.geometry / 2);

    std::array<std::vector<float>, 2> shifted = images.hdr;
    for (uint32_t y = 0; y < h; ++y)
        for (uint32_t x = 0; x + 2 < w; ++x)
            for (int c = 0; c < 4; ++c) shifted[1][4 * (size_t(y) * w + x) + c] = images.hdr[1][4 * (size_t(y) * w + x + 2) + c];
    const InterEyeDifference off_by_two = inter_eye_difference(shifted, images.depth, w, h, eyes);
    EXPECT_LT(same.rmse, 0.5 * off_by_two.rmse) << same.rmse << " vs " << off_by_two.rmse;

    const InterEyeDifference swapped = inter_eye_difference(images.hdr, images.depth, w, h, {eyes[1], eyes[0]});
    EXPECT_LT(same.rmse * swapped.geometry, 0.5 * swapped.rmse * same.geometry + 1e-12)
        << same.rmse << " vs swapped " << swapped.rmse << " (" << swapped.matched << " matched)";

    EXPECT_THROW(inter_eye_difference(images.hdr, images.depth, w + 1, h, eyes), std::invalid_argument);
}

}  // namespace
}  // namespace parallax
