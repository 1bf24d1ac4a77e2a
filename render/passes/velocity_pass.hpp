#pragma once
// Motion blur's object velocities (section 4.4; docs/rendering.md, "Depth of field and
// motion blur"): the instances whose transform changed since the previous frame, drawn
// with this frame's and the previous frame's transform, per eye.
//   velocity  (scene) -> object_velocity, velocity_depth
// object_velocity holds, where a moving instance is the nearest moving surface, its motion
// over the frame in uv units of the eye's image (rg), its screen depth (b, so the blur
// can tell whether that surface is the one the eye sees) and 1 (a); 0 elsewhere. The
// previous position is projected with the previous frame's view-projection with head
// motion, and with this frame's without, so a head movement alone gives zero velocity.
// See shaders/velocity.vert, shaders/velocity.frag.
#include <vector>

#include "render/frame_resources.hpp"
#include "render/frame_uniform_set.hpp"
#include "render/graph/render_graph.hpp"
#include "render/scene_gpu.hpp"

namespace parallax {

constexpr const char* kObjectVelocityImage = "object_velocity";
constexpr VkFormat kObjectVelocityFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

// One instance that moved: its index and its transform one frame earlier.
struct MovedInstance {
    int instance = 0;
    glm::mat4 previous_world{1.0f};
};

class VelocityPass final : public RenderPass {
public:
    VelocityPass(vk::VulkanContext& ctx, const Scene& scene, const SceneGpu& gpu, const FrameResources& frame,
                 bool head_motion);

    std::string name() const override { return "velocity"; }
    PassIO declare() const override;
    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;
    // This frame's moving instances (none on a first frame).
    void set_moved(std::vector<MovedInstance> moved) { moved_ = std::move(moved); }

private:
    vk::VulkanContext& ctx_;
    const Scene& scene_;
    const SceneGpu& gpu_;
    bool head_motion_;
    std::vector<MovedInstance> moved_;
    FrameUniformSet frame_set_;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
    vk::Handle<VkPipeline> pipeline_;
};

}  // namespace parallax
