// The render graph on the real device: passes nobody reads are dropped, order follows
// the data, a read before any write is refused, and the renderer reports what ran.
#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "render/graph/gpu_timer.hpp"
#include "render/graph/render_graph.hpp"
#include "render/ibl/compute_kernel.hpp"
#include "shaders/test_history_counter.comp.spv.h"
#include "tests/render/render_testing.hpp"

namespace parallax::testing {
namespace {

// Clears `target` (and reads `input` when given) — enough to exercise scheduling.
class ClearPass final : public RenderPass {
public:
    ClearPass(std::string name, std::string target, std::string input = {})
        : name_(std::move(name)), target_(std::move(target)), input_(std::move(input)) {}
    std::string name() const override { return name_; }
    PassIO declare() const override {
        PassIO io;
        if (!input_.empty()) io.sampled.push_back(input_);
        io.color.push_back({target_, {VK_FORMAT_R8G8B8A8_UNORM, SizeClass::Render, 2}, std::array<float, 4>{1, 0, 0, 1}});
        return io;
    }
    void prepare(const PassSetup& setup) override { view_mask = setup.view_mask; }
    void record(const PassContext&) override { ++recorded; }
    uint32_t view_mask = 99;
    int recorded = 0;

private:
    std::string name_, target_, input_;
};

// A depth-only pass that is not per eye (like the shadow pass): a fixed-size 3-layer image.
class LayerPass final : public RenderPass {
public:
    std::string name() const override { return "layers"; }
    PassIO declare() const override {
        PassIO io;
        io.depth = DepthWrite{"layered", {VK_FORMAT_D32_SFLOAT, SizeClass::Render, 3, VkExtent2D{64, 48}}, 1.0f};
        io.per_view = false;
        return io;
    }
    void prepare(const PassSetup& setup) override { view_mask = setup.view_mask; }
    void record(const PassContext& ctx) override {
        layers.push_back(ctx.eye_base);
        extent = ctx.extent;
    }
    uint32_t view_mask = 99;
    std::vector<uint32_t> layers;
    VkExtent2D extent{};
};

// Clears one level of a fraction image (or a mip chain) and keeps the viewport it got.
class FractionPass final : public RenderPass {
public:
    FractionPass(std::string name, std::string target, GraphImageDesc desc, uint32_t mip, float value,
                 std::string input = {})
        : name_(std::move(name)), target_(std::move(target)), input_(std::move(input)), desc_(desc), mip_(mip),
          value_(value) {}
    std::string name() const override { return name_; }
    PassIO declare() const override {
        PassIO io;
        if (!input_.empty()) io.sampled_mips.push_back({input_, mip_ - 1});
        io.color.push_back({target_, desc_, std::array<float, 4>{value_, 0, 0, 1}, mip_});
        return io;
    }
    void prepare(const PassSetup& setup) override { mip_views = setup.mip_views; }
    void record(const PassContext& ctx) override { extent = ctx.extent; }
    VkExtent2D extent{};
    std::map<std::string, std::vector<VkImageView>> mip_views;

private:
    std::string name_, target_, input_;
    GraphImageDesc desc_;
    uint32_t mip_;
    float value_;
};

// A compute pass on a 1×1 history image: adds 1 per frame (tests/render/shaders/).
class CounterPass final : public RenderPass {
public:
    explicit CounterPass(vk::VulkanContext& ctx)
        : kernel_(ctx.device(), test_history_counter_comp_spv, kBindings, 0, 4) {}
    std::string name() const override { return "counter"; }
    PassIO declare() const override {
        PassIO io;
        io.compute = true;
        GraphImageDesc desc{VK_FORMAT_R32_SFLOAT, SizeClass::Render, 1, VkExtent2D{1, 1}};
        desc.history = true;
        io.storage.push_back({"counter", desc, true});
        return io;
    }
    void prepare(const PassSetup& setup) override {
        view_mask = setup.view_mask;
        set_ = kernel_.new_set();
        kernel_.write_storage(set_, 0, setup.storage.at("counter"));
    }
    void record(const PassContext& ctx) override {
        kernel_.dispatch(ctx.cmd, set_, nullptr, 1, 1, 1);
        ++recorded;
    }
    uint32_t view_mask = 99;
    int recorded = 0;

private:
    static constexpr VkDescriptorType kBindings[] = {VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
    ibl::ComputeKernel kernel_;
    VkDescriptorSet set_ = VK_NULL_HANDLE;
};

float first_float(const std::vector<uint8_t>& bytes) {
    float value;
    std::memcpy(&value, bytes.data(), sizeof value);
    return value;
}

class RenderGraphTest : public VulkanTest {
protected:
    FrameExtents extents() const {
        FrameExtents e;
        e.render_full = {32, 16};
        e.panel = {32, 16};
        return e;
    }
    void run(RenderGraph& graph) {
        GpuTimer timer(ctx(), 8);
        ctx().submit_and_wait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            graph.record(cmd, timer);
        });
    }
};

TEST_F(RenderGraphTest, DropsPassesWhoseOutputNobodyUses) {
    ClearPass a("a", "image_a"), unused("unused", "image_unused"), b("b", "image_b", "image_a");
    RenderGraph graph(ctx());
    graph.add_pass(&a);
    graph.add_pass(&unused);
    graph.add_pass(&b);
    graph.add_output("image_b");
    graph.compile(extents(), StereoMode::Multiview);
    EXPECT_EQ(graph.pass_names(), (std::vector<std::string>{"a", "b"}));
    run(graph);
    EXPECT_EQ(a.recorded, 1);
    EXPECT_EQ(b.recorded, 1);
    EXPECT_EQ(unused.recorded, 0);
    EXPECT_EQ(a.view_mask, 0b11u);
}

TEST_F(RenderGraphTest, TwoPassRecordsEachPassOncePerEye) {
    ClearPass a("a", "image_a");
    RenderGraph graph(ctx());
    graph.add_pass(&a);
    graph.add_output("image_a");
    graph.compile(extents(), StereoMode::TwoPass);
    run(graph);
    EXPECT_EQ(a.recorded, 2);
    EXPECT_EQ(a.view_mask, 0u);
}

// Not per eye: recorded once per layer (eye_base = layer), view mask 0, at the image's
// fixed extent, in both stereo modes; its depth image is then sampled by the reader.
TEST_F(RenderGraphTest, APassThatIsNotPerViewIsRecordedOncePerLayerAtItsFixedExtent) {
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        LayerPass layered;
        ClearPass reader("reader", "image_r", "layered");
        RenderGraph graph(ctx());
        graph.add_pass(&layered);
        graph.add_pass(&reader);
        graph.add_output("image_r");
        graph.compile(extents(), mode);
        run(graph);
        EXPECT_EQ(layered.layers, (std::vector<uint32_t>{0, 1, 2})) << to_string(mode);
        EXPECT_EQ(layered.view_mask, 0u);
        EXPECT_EQ(layered.extent.width, 64u);
        EXPECT_EQ(layered.extent.height, 48u);
        EXPECT_EQ(graph.image("layered").info().extent.width, 64u);
        EXPECT_EQ(graph.image("layered").info().layers, 3u);
    }
}

TEST_F(RenderGraphTest, RefusesAReadBeforeAnyWrite) {
    ClearPass b("b", "image_b", "image_a"), a("a", "image_a");
    RenderGraph graph(ctx());
    graph.add_pass(&b);
    graph.add_pass(&a);
    graph.add_output("image_b");
    EXPECT_THROW(graph.compile(extents(), StereoMode::Multiview), std::logic_error);
}

TEST_F(RenderGraphTest, RefusesAnOutputNobodyWrites) {
    ClearPass a("a", "image_a");
    RenderGraph graph(ctx());
    graph.add_pass(&a);
    graph.add_output("missing");
    EXPECT_THROW(graph.compile(extents(), StereoMode::Multiview), std::logic_error);
}

// ½ and ¼ images are allocated at fractions of the full render size and rendered at the
// same fraction of the governor's scaled size; a mip chain's levels are attachments.
TEST_F(RenderGraphTest, FractionImagesAndMipLevelsFollowTheRenderScale) {
    GraphImageDesc quarter{VK_FORMAT_R8G8B8A8_UNORM, SizeClass::Render, 2};
    quarter.divisor = 4;
    GraphImageDesc chain{VK_FORMAT_R8G8B8A8_UNORM, SizeClass::Render, 2};
    chain.divisor = 2;
    chain.mips = 3;
    FractionPass q("quarter", "q", quarter, 0, 1.0f);
    FractionPass level0("level0", "chain", chain, 0, 1.0f), level1("level1", "chain", chain, 1, 0.5f, "chain"),
        level2("level2", "chain", chain, 2, 0.25f, "chain");
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        RenderGraph graph(ctx());
        for (RenderPass* pass : std::initializer_list<RenderPass*>{&q, &level0, &level1, &level2}) graph.add_pass(pass);
        graph.add_output("q");
        graph.add_output("chain");
        FrameExtents e = extents();  // 32 × 16
        e.render_full = {30, 18};
        graph.compile(e, mode);
        EXPECT_EQ(graph.image("q").info().extent.width, 8u);  // ceil(30 / 4)
        EXPECT_EQ(graph.image("q").info().extent.height, 5u);
        EXPECT_EQ(graph.image("chain").info().mip_levels, 3u);
        run(graph);
        EXPECT_EQ(q.extent.width, 8u);
        EXPECT_EQ(level1.extent.width, 8u);  // 30 / 2 / 2, rounded up
        EXPECT_EQ(level2.extent.width, 4u);
        EXPECT_EQ(level2.extent.height, 3u);
        ASSERT_EQ(level2.mip_views.at("chain").size(), 3u);
        EXPECT_NE(level2.mip_views.at("chain")[1], VK_NULL_HANDLE);
        graph.set_resolution_scale(0.5f);  // render 15 × 9
        run(graph);
        EXPECT_EQ(q.extent.width, 4u);
        EXPECT_EQ(q.extent.height, 3u);
        EXPECT_EQ(level0.extent.width, 8u);
        EXPECT_EQ(level2.extent.width, 2u);
    }
}

// A compute pass reads and writes a history image: it counts frames, is recorded once in
// either stereo mode with view mask 0, and starts again from zero after a reset; a scale
// change does not reset a fixed-size history image. The count is read back from host memory.
TEST_F(RenderGraphTest, HistoryImagesPersistAcrossFramesUntilReset) {
    for (StereoMode mode : {StereoMode::Multiview, StereoMode::TwoPass}) {
        CounterPass counter(ctx());
        RenderGraph graph(ctx());
        graph.add_pass(&counter);
        graph.add_readback("counter");
        graph.compile(extents(), mode);
        EXPECT_EQ(graph.pass_names(), (std::vector<std::string>{"counter"}));
        run(graph);
        EXPECT_EQ(first_float(graph.readback("counter")), 1.0f);
        run(graph);
        run(graph);
        EXPECT_EQ(first_float(graph.readback("counter")), 3.0f);
        EXPECT_EQ(counter.recorded, 3);
        EXPECT_EQ(counter.view_mask, 0u);
        graph.reset_history();
        run(graph);
        EXPECT_EQ(first_float(graph.readback("counter")), 1.0f);
        graph.set_resolution_scale(0.5f);
        run(graph);
        EXPECT_EQ(first_float(graph.readback("counter")), 2.0f) << "a 1×1 history image survives a scale change";
        graph.compile(extents(), mode);
        run(graph);
        EXPECT_EQ(first_float(graph.readback("counter")), 1.0f) << "recompiling starts the history again";
    }
}

// A history image read early in the frame keeps its (later) writer alive, and the read
// before this frame's write is the previous frame's, not an error.
TEST_F(RenderGraphTest, AHistoryReaderKeepsTheLaterWriterAlive) {
    GraphImageDesc history{VK_FORMAT_R8G8B8A8_UNORM, SizeClass::Render, 2};
    history.history = true;
    ClearPass reader("reader", "image_r", "previous");
    FractionPass writer("writer", "previous", history, 0, 1.0f);
    RenderGraph graph(ctx());
    graph.add_pass(&reader);
    graph.add_pass(&writer);
    graph.add_output("image_r");
    graph.compile(extents(), StereoMode::Multiview);
    EXPECT_EQ(graph.pass_names(), (std::vector<std::string>{"reader", "writer"}));
    run(graph);
    run(graph);
    EXPECT_EQ(reader.recorded, 2);
}

// Without effects the forward pass writes the display image itself (no composite:
// tests/render/display_from_forward_test.cpp).
TEST_F(RenderGraphTest, RendererRunsForwardLensMesh) {
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    Scene scene;
    add_emissive_square(scene, glm::vec3(0, 0, -1), 0.1f, glm::vec3(1.0f));
    StereoRenderer renderer(ctx(), small_hmd(64, 64, fov, fov), scene, RendererOptions{});
    EXPECT_EQ(renderer.pass_names(), (std::vector<std::string>{"forward", "lens_mesh"}));
    FrameStats stats = renderer.render(Pose{});
    ASSERT_EQ(stats.passes.size(), 2u);
    EXPECT_EQ(stats.passes[0].pass, "forward");
    for (const PassTime& p : stats.passes) EXPECT_GT(p.gpu_ms, 0.0) << p.pass << ": end timestamp not after begin";
    EXPECT_EQ(stats.draws, 1u);
}

}  // namespace
}  // namespace parallax::testing

namespace parallax::testing {
namespace {

class ResolutionScaleTest : public VulkanTest {};

TEST_F(ResolutionScaleTest, ScaleShrinksTheRenderAndOptionallyThePanel) {
    const EyeFov fov{-0.8f, 0.8f, 0.8f, -0.8f};
    const Scene scene = lit_boxes_scene();
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    options.hdr_output = true;
    StereoRenderer renderer(ctx(), small_hmd(80, 64, fov, fov), scene, options);
    renderer.set_resolution_scale(0.5f);
    renderer.render(Pose{});
    StereoImages images = renderer.read_back();
    EXPECT_EQ(images.hdr_width, 40u);
    EXPECT_EQ(images.hdr_height, 32u);
    EXPECT_EQ(images.panel_width, 80u);  // a real panel stays native

    options.panel_follows_scale = true;
    StereoRenderer headless(ctx(), small_hmd(80, 64, fov, fov), scene, options);
    headless.set_resolution_scale(0.5f);
    headless.render(Pose{});
    images = headless.read_back();
    EXPECT_EQ(images.panel_width, 40u);
    EXPECT_EQ(images.panel_height, 32u);
    int lit = 0;
    for (size_t i = 0; i < images.panel[1].size(); i += 4) lit += images.panel[1][i] > 20;
    EXPECT_GT(lit, 100) << "the scaled panel shows the scene";
}

// The timer measures: in one command buffer, clearing 16× the texels takes more than 2×
// as long (a ratio in one run, the median of 5, so a loaded machine cannot fake or break
// it), and every pass's end timestamp is after its begin (> 0 ms: read() clamps a
// backwards pair to 0).
TEST_F(RenderGraphTest, GpuTimerMeasuresKnownWork) {
    const VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
    const vk::Image small(ctx(), {VK_FORMAT_R32G32B32A32_SFLOAT, {512, 512}, 1, 1, usage});
    const vk::Image large(ctx(), {VK_FORMAT_R32G32B32A32_SFLOAT, {2048, 2048}, 1, 1, usage});
    GpuTimer timer(ctx(), 2);
    std::vector<double> ratios;
    for (int round = 0; round < 5; ++round) {
        ctx().submit_and_wait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            for (const vk::Image* image : {&small, &large}) {
                timer.begin(cmd, image == &small ? "small" : "large");
                vk::transition(cmd, *image,
                               {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_NONE,
                                0, VK_PIPELINE_STAGE_2_CLEAR_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT});
                const VkClearColorValue value{{0.25f, 0.5f, 0.75f, 1.0f}};
                const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                vkCmdClearColorImage(cmd, image->get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
                timer.end(cmd);
            }
        });
        const std::vector<PassTime> times = timer.read();
        ASSERT_EQ(times.size(), 2u);
        EXPECT_EQ(times[0].pass, "small");
        EXPECT_GT(times[0].gpu_ms, 0.0);
        EXPECT_GT(times[1].gpu_ms, 0.0);
        ratios.push_back(times[1].gpu_ms / std::max(times[0].gpu_ms, 1e-9));
    }
    std::sort(ratios.begin(), ratios.end());
    EXPECT_GT(ratios[2], 2.0) << "16x the texels cleared should take > 2x the time (median ratio)";
    RecordProperty("median_ratio", std::to_string(ratios[2]));
}

}  // namespace
}  // namespace parallax::testing
