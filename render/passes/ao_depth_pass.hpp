#pragma once
// The depth prepass of ambient obscurance (section 4.6 of the algorithms digest;
// render/passes/ao_pass.hpp): the opaque draws' reverse-Z depth of both eyes into ao_depth,
// before the forward pass, so that the obscurance is known when forward shades the ambient
// term. Only in a frame whose scene has effects.ao. Normals are not stored: ao.frag
// reconstructs them from this depth (the height field the test runs on anyway).
#include "render/draw_list.hpp"
#include "render/frame_resources.hpp"
#include "render/frame_uniform_set.hpp"
#include "render/graph/render_graph.hpp"
#include "render/scene_gpu.hpp"

namespace parallax {

constexpr const char* kAoDepthImage = "ao_depth";

class AoDepthPass final : public RenderPass {
public:
    AoDepthPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame);

    std::string name() const override { return "ao_depth"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

    // The forward pass's draw list of this frame (its opaque part is drawn).
    void set_draws(const DrawList& draws) { opaque_ = draws.opaque; }

private:
    vk::VulkanContext& ctx_;
    const Scene& scene_;
    const SceneGpu& gpu_;
    FrameUniformSet frame_set_;
    std::vector<DrawItem> opaque_;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
