#pragma once
// The shared mechanism of image-to-image passes: one fullscreen quad per view
// (fullscreen_quad.hpp), the frame uniforms at set 0 binding 0, the sampled input arrays at
// bindings 1, 2, …, a pass's own uniform table (if any) at a binding past them, the eye (and
// whatever a subclass adds) in push constants. A subclass names itself, declares its IO and
// brings its shader; one that draws geometry of its own (the lens mesh) adds its vertex
// input and replaces the draw.
#include <cstring>
#include <optional>
#include <span>
#include <vector>

#include "render/frame_resources.hpp"
#include "render/graph/render_graph.hpp"

namespace parallax {

struct FullscreenInput {
    std::string image;
    // Bound when the pass does not declare the image this frame (an optional input whose
    // effect is off), so the descriptor stays valid; null: the input is always declared.
    VkImageView standin = VK_NULL_HANDLE;
    // A depth image (no linear filtering): bound with the nearest sampler.
    bool nearest = false;
};

// A uniform buffer of the pass's own (a table it fills once), at a binding past the inputs'.
struct FullscreenUniform {
    uint32_t binding = 0;
    VkBuffer buffer = VK_NULL_HANDLE;
    VkDeviceSize bytes = 0;
};

struct FullscreenConfig {
    std::vector<FullscreenInput> inputs;     // binding 1 + index
    uint32_t push_bytes = sizeof(uint32_t);  // starts with the eye_base uint
    std::vector<uint32_t> specialization;    // constant_id i = specialization[i]
    std::span<const uint32_t> vertex_spirv;  // empty: shaders/fullscreen.vert
    std::optional<FullscreenUniform> uniform = std::nullopt;
};

class FullscreenPass : public RenderPass {
public:
    FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame, std::string input,
                   std::span<const uint32_t> fragment_spirv, std::span<const uint32_t> vertex_spirv = {});
    FullscreenPass(vk::VulkanContext& ctx, const FrameResources& frame, std::span<const uint32_t> fragment_spirv,
                   FullscreenConfig config);

    void prepare(const PassSetup& setup) override;
    void record(const PassContext& ctx) override;
    // Reads another image as the first input from the next compile on (declare() and
    // prepare() take the name from here): how a renderer reroutes around a pass it drops.
    void set_input(std::string image) { config_.inputs.front().image = std::move(image); }
    // The same for input `index` (binding 1 + index): a further input rerouted so.
    void set_input(size_t index, std::string image) { config_.inputs.at(index).image = std::move(image); }

protected:
    const std::string& input() const { return config_.inputs.front().image; }
    // Called before the pipeline is built: vertex input, specialisation constants.
    virtual void describe(vk::GraphicsPipelineDesc& desc) const { (void)desc; }
    // After the pipeline, set and eye are bound: the quad covering the viewport.
    virtual void draw(const PassContext& ctx);
    bool multiview() const { return view_mask_ != 0; }
    // A further pipeline, the same but for this specialisation (before the first prepare):
    // for a pass that draws parts of its geometry with different shader variants (the lens
    // mesh). Returns its number for bind_variant.
    size_t add_variant(std::vector<uint32_t> specialization);
    // Binds pipeline `variant`: 0 the pass's own, i > 0 the i-th add_variant's (the same
    // layout, so the set and the push constants stay bound).
    void bind_variant(VkCommandBuffer cmd, size_t variant) const;
    // The push-constant bytes for one recording; the first 4 are the eye_base.
    virtual std::vector<uint8_t> push_constants(const PassContext& ctx) const;
    // A push-constant struct (mirroring the shader's `Params`) as those bytes.
    template <class Push>
    static std::vector<uint8_t> push_bytes(const Push& push) {
        std::vector<uint8_t> bytes(sizeof push);
        std::memcpy(bytes.data(), &push, sizeof push);
        return bytes;
    }

private:
    vk::VulkanContext& ctx_;
    const FrameResources& frame_;
    std::span<const uint32_t> fragment_spirv_;
    FullscreenConfig config_;
    vk::Handle<VkDescriptorSetLayout> set_layout_;
    vk::Handle<VkDescriptorPool> pool_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
    vk::Handle<VkPipelineLayout> layout_;
    uint32_t view_mask_ = ~0u;
    std::vector<VkFormat> color_formats_;
    vk::Handle<VkPipeline> pipeline_;
    std::vector<std::vector<uint32_t>> variants_;            // add_variant's specialisations
    std::vector<vk::Handle<VkPipeline>> variant_pipelines_;  // and their pipelines
};

}  // namespace parallax
