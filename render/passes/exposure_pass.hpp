#pragma once
// The luminance meter's reduction and the eye's adaptation (section 4.1), a compute pass:
// one workgroup reduces the ¼-size log-luminance image of both eyes to one geometric
// mean and steps the adapted luminance, a 1×1 history image ("exposure": x = this frame's
// Y', y = adapted Y') that the composite of both eyes reads. See shaders/exposure.comp.
#include "render/graph/render_graph.hpp"
#include "render/ibl/compute_kernel.hpp"
#include "render/scene/effects.hpp"

namespace parallax {

// This frame's place in display time (docs/frame-loop.md, "Δt").
struct FrameTime {
    double dt_s = 0.0;  // predicted display time minus the previous frame's; 0 after a snap
};

class ExposurePass final : public RenderPass {
public:
    ExposurePass(vk::VulkanContext& ctx, const TonemapEffect& tonemap);

    std::string name() const override { return "exposure"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;

    void set_frame_time(const FrameTime& time) { time_ = time; }

private:
    TonemapEffect tonemap_;
    ibl::ComputeKernel kernel_;
    vk::Handle<VkSampler> nearest_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    FrameTime time_;
};

}  // namespace parallax
