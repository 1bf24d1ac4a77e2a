#pragma once
// The render graph owns the frame's images and decides pass order, barriers and which
// passes run. A pass only declares what it reads and writes; the graph creates the images
// (sized relative to the eye's render or panel resolution), sorts passes by their data
// dependencies, drops passes whose outputs nobody uses, places synchronization2 barriers,
// and opens the dynamic-rendering scope — multiview (one scope, view mask 0b11) or the
// two-pass fallback (one scope per eye on a single layer).
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/graph/gpu_timer.hpp"
#include "render/vk/image.hpp"

namespace parallax {

enum class StereoMode { Multiview, TwoPass };
const char* to_string(StereoMode mode);

// Render-class images follow the render resolution (eye resolution × governor scale);
// panel-class images follow the headset panel. Images are allocated at full size and the
// scale picks the rendered sub-rectangle, so a resolution change costs no reallocation.
enum class SizeClass { Render, Panel };

struct GraphImageDesc {
    // A constructor rather than an aggregate: the passes' {format, size, layers} stay
    // valid (and -Wmissing-field-initializers quiet) with the optional fourth field.
    GraphImageDesc(VkFormat format_ = VK_FORMAT_R8G8B8A8_UNORM, SizeClass size_ = SizeClass::Render,
                   uint32_t layers_ = 2, std::optional<VkExtent2D> fixed_extent_ = std::nullopt)
        : format(format_), size(size_), layers(layers_), fixed_extent(fixed_extent_) {}

    VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
    SizeClass size = SizeClass::Render;
    uint32_t layers = 2;  // one per eye
    // An absolute size instead of the size class (a shadow map's resolution does not
    // follow the eyes or the governor's scale).
    std::optional<VkExtent2D> fixed_extent;
};

struct ColorWrite {
    std::string image;
    GraphImageDesc desc;
    std::optional<std::array<float, 4>> clear;  // nullopt: keep contents (load)
};

struct DepthWrite {
    std::string image;
    GraphImageDesc desc;
    std::optional<float> clear;
};

// What one pass declares.
struct PassIO {
    std::vector<std::string> sampled;  // read in shaders, whole array
    std::vector<ColorWrite> color;
    std::optional<DepthWrite> depth;
    SizeClass extent = SizeClass::Render;  // the viewport it renders
    // Runs in the frame's second submit (composite), after the newest pose is known:
    // the passes that turn finished eye images into panel images (distortion, timewarp).
    bool late = false;
    // false: not an eye pass (a shadow map). The graph records it once, not once per eye,
    // with view mask 0; an attachment with several layers gets one rendering scope per
    // layer, and PassContext::eye_base carries the layer index. The viewport is then the
    // attachment's fixed extent (or its size class).
    bool per_view = true;
};

// A frame is recorded as one submit (All) or as Scene then Composite, so that the late
// passes can use a pose sampled after the scene was rendered.
enum class FramePhase { All, Scene, Composite };

struct PassSetup {
    uint32_t view_mask = 0;  // pipeline view mask: 0b11 multiview, 0 two-pass
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    // Sampled inputs by name (array views), valid until the next compile.
    std::map<std::string, VkImageView> sampled;
};

struct PassContext {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{};    // the viewport in pixels
    uint32_t eye_base = 0;  // added to gl_ViewIndex: 0 in multiview, the eye in two-pass;
                            // the layer for a pass that is not per view
};

class RenderPass {
public:
    virtual ~RenderPass() = default;
    virtual std::string name() const = 0;
    virtual PassIO declare() const = 0;
    // After images exist: (re)build pipelines for the view mask, write descriptors.
    virtual void prepare(const PassSetup& setup) = 0;
    virtual void record(const PassContext& ctx) = 0;
};

struct FrameExtents {
    VkExtent2D render_full{};  // render-class image size (eye resolution)
    VkExtent2D panel{};
    float resolution_scale = 1.0f;
    // Headless replays on a simulated display: nothing scans the panel out, so the
    // governor's scale may shrink the panel passes too (docs/rendering.md).
    bool panel_follows_scale = false;
    VkExtent2D render() const;
    VkExtent2D panel_rendered() const;  // the panel viewport
};

class RenderGraph {
public:
    explicit RenderGraph(vk::VulkanContext& ctx);

    void add_pass(RenderPass* pass);  // not owned; kept alive by the renderer
    // An image the caller reads after the frame (left in TRANSFER_SRC layout).
    void add_output(const std::string& image);

    void compile(const FrameExtents& extents, StereoMode mode);
    void set_resolution_scale(float scale) { extents_.resolution_scale = scale; }
    void record(VkCommandBuffer cmd, GpuTimer& timer, FramePhase phase = FramePhase::All);

    const vk::Image& image(const std::string& name) const;
    const FrameExtents& extents() const { return extents_; }
    // The passes that run, in order (after culling).
    std::vector<std::string> pass_names() const;

private:
    struct ImageState {
        VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
        VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
        VkAccessFlags2 access = 0;
    };
    struct Node {
        RenderPass* pass;
        PassIO io;
    };

    std::vector<Node> sort_and_cull() const;
    void create_images();
    VkExtent2D extent_of(const GraphImageDesc& desc) const;
    VkExtent2D viewport_of(const Node& node) const;
    void barrier(VkCommandBuffer cmd, const std::string& image, VkImageLayout layout,
                 VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool discard);
    void record_node(VkCommandBuffer cmd, const Node& node);
    void begin_rendering(VkCommandBuffer cmd, const Node& node, VkExtent2D extent, std::optional<uint32_t> layer);

    vk::VulkanContext& ctx_;
    std::vector<RenderPass*> passes_;
    std::vector<std::string> outputs_;
    std::vector<Node> schedule_;
    std::map<std::string, GraphImageDesc> descs_;
    std::map<std::string, VkImageUsageFlags> usage_;
    std::map<std::string, vk::Image> images_;
    std::map<std::string, ImageState> states_;
    FrameExtents extents_;
    StereoMode mode_ = StereoMode::Multiview;
};

}  // namespace parallax
