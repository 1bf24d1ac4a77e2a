#pragma once
// The render graph owns the frame's images and decides pass order, barriers and which
// passes run. A pass only declares what it reads and writes; the graph creates the images
// (sized relative to the eye's render or panel resolution), sorts passes by their data
// dependencies, drops passes whose outputs nobody uses, places synchronization2 barriers,
// and opens the dynamic-rendering scope — multiview (one scope, view mask 0b11) or the
// two-pass fallback (one scope per eye on a single layer).
//
// What the post-processing chain needs (docs/rendering.md, "HDR chain"):
// - fractions of the render size: GraphImageDesc::divisor (½, ¼, … per axis); the
//   rendered part follows the governor's scale like the full-size images do;
// - mip chains: GraphImageDesc::mips; a write or a read may name one level
//   (ColorWrite::mip, StorageWrite::mip, PassIO::sampled_mips), barriers are per level;
// - compute passes: PassIO::compute, with storage images (PassIO::storage) and sampled
//   images; the pass records its dispatches, the graph places the barriers;
// - history images (GraphImageDesc::history) keep their contents from one frame to the
//   next: a pass that reads one before this frame's writer sees the previous frame. They
//   read as zero after compile(), after reset_history() (a time jump) and, for images
//   in render pixels, after a change of the resolution scale;
// - read-backs (add_readback): small images copied to host-visible memory right after
//   their writer, readable after the frame's fence (the exposure for the report).
//
// Multisampling (docs/rendering.md, "Anti-aliasing") is a property of the frame, not of a
// pass: compile() takes the sample count. A pass that draws the scene's geometry — an eye
// pass (per view, not late, not compute) with a depth attachment — then renders into
// multisampled twins of its colour and depth attachments, which the graph creates
// (transient where no later pass loads them) and resolves into the images the pass
// declared at the end of its rendering scope: colour by the average, depth by
// depth_resolve_mode(). Passes declare nothing new; they build their pipelines for
// PassSetup::samples. Every later pass reads the resolved, single-sampled images.
#include <array>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "render/graph/gpu_timer.hpp"
#include "render/graph/pass_statistics.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"

namespace parallax {

enum class StereoMode { Multiview, TwoPass };
const char* to_string(StereoMode mode);

// Render-class images follow the render resolution (eye resolution × governor scale);
// panel-class images follow the headset panel. Images are allocated at full size and the
// scale picks the rendered sub-rectangle, so a resolution change costs no reallocation.
enum class SizeClass { Render, Panel };

// ceil(extent / divisor) per axis, at least 1: the size of a fraction image.
VkExtent2D fraction_of(VkExtent2D extent, uint32_t divisor);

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
    // Render- or panel-class size divided by this per axis (2: ½, 4: ¼, …).
    uint32_t divisor = 1;
    uint32_t mips = 1;     // level l is fraction_of(size, 2^l)
    bool history = false;  // persists across frames (see the top of this file)
};

struct ColorWrite {
    std::string image;
    GraphImageDesc desc;
    std::optional<std::array<float, 4>> clear;  // nullopt: keep contents (load)
    uint32_t mip = 0;
};

// A storage image a compute pass writes (GENERAL layout, imageLoad/imageStore).
struct StorageWrite {
    std::string image;
    GraphImageDesc desc;
    // true: the pass also reads what was there (an earlier pass's output, or the previous
    // frame's for a history image); false: it overwrites every texel it owns.
    bool keep = false;
    uint32_t mip = 0;
};

// One level of a mip-chain image, sampled.
struct SampledMip {
    std::string image;
    uint32_t mip = 0;
};

struct DepthWrite {
    std::string image;
    GraphImageDesc desc;
    std::optional<float> clear;
};

// What one pass declares.
struct PassIO {
    std::vector<std::string> sampled;  // read in shaders, whole array (every mip)
    std::vector<SampledMip> sampled_mips;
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
    // A compute pass: no rendering scope, no attachments; it declares `storage` and
    // `sampled` images and records its own dispatches once per frame (both eyes: layers).
    bool compute = false;
    std::vector<StorageWrite> storage;
};

// A frame is recorded as one submit (All) or as Scene then Composite, so that the late
// passes can use a pose sampled after the scene was rendered.
enum class FramePhase { All, Scene, Composite };

struct PassSetup {
    uint32_t view_mask = 0;  // pipeline view mask: 0b11 multiview, 0 two-pass
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;  // the pass's attachments' (see the top)
    std::vector<VkFormat> color_formats;
    VkFormat depth_format = VK_FORMAT_UNDEFINED;
    // Sampled inputs by name (array views), valid until the next compile.
    std::map<std::string, VkImageView> sampled;
    // Storage images by name (array view of the declared mip), GENERAL layout.
    std::map<std::string, VkImageView> storage;
    // Array views of single levels, for the images named in sampled_mips (index = mip).
    std::map<std::string, std::vector<VkImageView>> mip_views;
};

struct PassContext {
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    VkExtent2D extent{};    // the viewport in pixels
    uint32_t eye_base = 0;  // added to gl_ViewIndex: 0 in multiview, the eye in two-pass;
                            // the layer for a pass that is not per view
    VkExtent2D render{};    // the rendered part of full-size render-class images (any pass)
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

// The sample counts this device renders colour and depth attachments at (1 always).
std::vector<uint32_t> supported_sample_counts(const vk::VulkanContext& ctx);
// How multisampled depth is resolved: the later passes that read depth (depth of field,
// motion blur, the flare's occlusion test) want the nearest surface of the pixel, which in
// reverse-Z is the largest value: MAX where the device offers it, else SAMPLE_ZERO (a depth
// some surface really has, never an average of two; lavapipe offers only SAMPLE_ZERO and
// AVERAGE).
VkResolveModeFlagBits choose_depth_resolve_mode(VkPhysicalDevice device);
const char* to_string(VkResolveModeFlagBits mode);

class RenderGraph {
public:
    explicit RenderGraph(vk::VulkanContext& ctx);

    void add_pass(RenderPass* pass);  // not owned; kept alive by the renderer
    // The same pass rebuilt with other settings (a governor knob): `now` takes `old`'s place;
    // takes effect at the next compile(). std::logic_error when `old` is not in the graph.
    void replace_pass(const RenderPass* old, RenderPass* now);
    // An image the caller reads after the frame (left in TRANSFER_SRC layout).
    void add_output(const std::string& image);
    // A small image (a 1×1 exposure) copied to host memory after its writer each frame.
    void add_readback(const std::string& image);
    // Layer `layer`, mip 0 of a read-back image as of the last recorded frame (after its
    // fence), tightly packed.
    std::vector<uint8_t> readback(const std::string& image, uint32_t layer = 0) const;

    // `samples`: the frame's MSAA count, one of supported_sample_counts().
    void compile(const FrameExtents& extents, StereoMode mode, uint32_t samples = 1);
    // A new scale invalidates the history images measured in render pixels.
    void set_resolution_scale(float scale);
    // History images read as zero in the next frame (a time jump, a discontinuity).
    void reset_history() { reset_all_history_ = true; }
    // `counters`: also bracket each pass with a pipeline-statistics query (null: none).
    void record(VkCommandBuffer cmd, GpuTimer& timer, FramePhase phase = FramePhase::All,
                PassStatistics* counters = nullptr);

    const vk::Image& image(const std::string& name) const;
    const FrameExtents& extents() const { return extents_; }
    // The passes that run, in order (after culling).
    std::vector<std::string> pass_names() const;
    uint32_t samples() const { return samples_; }
    VkResolveModeFlagBits depth_resolve_mode() const { return depth_resolve_mode_; }
    // The passes that render multisampled, and whether their transient twins got lazily
    // allocated memory (false on lavapipe, which has no such memory type).
    std::vector<std::string> multisampled_passes() const;
    bool transient_lazily_allocated() const;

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
    struct Readback {
        std::string image;
        vk::Buffer buffer;
        size_t layer_bytes = 0;
    };

    std::vector<Node> sort_and_cull() const;
    bool multisampled(const Node& node) const;
    void declare_multisampled_twins();
    void create_images();
    VkExtent2D extent_of(const GraphImageDesc& desc) const;
    VkExtent2D viewport_of(const Node& node) const;
    // Every level from `mip` (count levels; ~0u: all) to `layout`.
    void barrier(VkCommandBuffer cmd, const std::string& image, VkImageLayout layout,
                 VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool discard, uint32_t mip = 0,
                 uint32_t count = ~0u);
    void barriers_for(VkCommandBuffer cmd, const Node& node);
    void clear_history(VkCommandBuffer cmd);
    void make_mip_views(const std::string& name, const vk::Image& image);
    void copy_readbacks(VkCommandBuffer cmd, const Node& node);
    VkImageView attachment_view(const std::string& name, uint32_t mip, std::optional<uint32_t> layer) const;
    void attachment_barriers(VkCommandBuffer cmd, const Node& node);
    void record_node(VkCommandBuffer cmd, const Node& node);
    // Draw: the pass's scope. ResolveOnly: a scope that only loads a multisampled pass's
    // twins (both layers) and resolves them.
    enum class Scope { Draw, ResolveOnly };
    void begin_rendering(VkCommandBuffer cmd, const Node& node, VkExtent2D extent, std::optional<uint32_t> layer,
                         Scope scope = Scope::Draw);
    // Two-pass multisampling resolves both eyes in one scope after the eyes' scopes instead
    // of each eye's scope resolving its own layer: lavapipe (Mesa 22.3) resolves from and
    // into layer 0 whatever layer the views start at, which left the right eye unresolved.
    void resolve_both_eyes(VkCommandBuffer cmd, const Node& node, VkExtent2D extent);

    vk::VulkanContext& ctx_;
    std::vector<RenderPass*> passes_;
    std::vector<std::string> outputs_;
    std::vector<Node> schedule_;
    std::map<std::string, GraphImageDesc> descs_;
    std::map<std::string, VkImageUsageFlags> usage_;
    std::map<std::string, vk::Image> images_;
    std::map<std::string, std::vector<ImageState>> states_;  // per mip
    // Per image with mips > 1: [mip] array view, [mip][layer] layer views.
    std::map<std::string, std::vector<vk::Handle<VkImageView>>> mip_array_views_;
    std::map<std::string, std::vector<std::vector<vk::Handle<VkImageView>>>> mip_layer_views_;
    std::vector<std::string> readback_names_;
    std::vector<Readback> readbacks_;
    bool reset_all_history_ = true;
    bool reset_render_history_ = false;
    FrameExtents extents_;
    StereoMode mode_ = StereoMode::Multiview;
    uint32_t samples_ = 1;
    VkResolveModeFlagBits depth_resolve_mode_ = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
    std::set<std::string> twins_;         // the multisampled twins' names (msaa_twin())
    std::set<std::string> stored_twins_;  // twins a later multisampled pass loads: kept, not transient
};

}  // namespace parallax
