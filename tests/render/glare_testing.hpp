#pragma once
// What the bloom and flare tests share: one frame's HDR image after the chain's effects
// (`--hdr`), and which eyes this device renders right in a stereo mode.
#include <string>
#include <vector>

#include "tests/render/render_testing.hpp"

namespace parallax::testing {

struct HdrFrame {
    StereoImages images;
    FrameStats stats;
};

// One frame, no distortion, with the HDR read-back; `scale`: the render-resolution scale.
HdrFrame render_hdr_frame(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, StereoMode mode,
                          float scale = 1.0f);

// Both eyes, except multiview's view 1 on a device that renders it wrongly (lavapipe:
// docs/rendering.md, "Multiview on lavapipe"); the test then judges eye 0 and skips.
std::vector<uint32_t> judged_eyes(vk::VulkanContext& ctx, StereoMode mode);

// For a parameterised test's name.
std::string mode_name(const ::testing::TestParamInfo<StereoMode>& info);

}  // namespace parallax::testing

// After a multiview test has judged what it can: skip, with the reason, when eye 1 was not.
#define PX_SKIP_IF_EYE1_NOT_JUDGED(mode)                                                           \
    do {                                                                                           \
        if ((mode) == ::parallax::StereoMode::Multiview)                                           \
            if (const auto reason = ::parallax::testing::multiview_view1_skip_reason(ctx()))       \
                GTEST_SKIP() << "eye 1 not judged (eye 0 was): " << *reason;                      \
    } while (false)
