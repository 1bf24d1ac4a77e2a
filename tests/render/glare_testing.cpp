#include "tests/render/glare_testing.hpp"

namespace parallax::testing {

HdrFrame render_hdr_frame(vk::VulkanContext& ctx, const HmdProfile& hmd, const Scene& scene, StereoMode mode,
                          float scale) {
    RendererOptions options;
    options.stereo = mode;
    options.distortion = false;
    options.hdr_output = true;
    options.resolution_scale = scale;
    StereoRenderer renderer(ctx, hmd, scene, options);
    HdrFrame frame;
    frame.stats = renderer.render(Pose{});
    frame.images = renderer.read_back();
    return frame;
}

std::vector<uint32_t> judged_eyes(vk::VulkanContext& ctx, StereoMode mode) {
    if (mode == StereoMode::Multiview && multiview_view1_skip_reason(ctx)) return {0};
    return {0, 1};
}

std::string mode_name(const ::testing::TestParamInfo<StereoMode>& info) { return to_string(info.param); }

}  // namespace parallax::testing
