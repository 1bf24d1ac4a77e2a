#include "render/graph/render_graph.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

namespace parallax {

const char* to_string(StereoMode mode) { return mode == StereoMode::Multiview ? "multiview" : "two_pass"; }

namespace {

VkExtent2D scaled(VkExtent2D full, float scale) {
    auto s = [scale](uint32_t v) { return std::max(1u, static_cast<uint32_t>(std::lround(v * scale))); };
    return {s(full.width), s(full.height)};
}

}  // namespace

VkExtent2D FrameExtents::render() const { return scaled(render_full, resolution_scale); }

VkExtent2D FrameExtents::panel_rendered() const {
    return panel_follows_scale ? scaled(panel, resolution_scale) : panel;
}

RenderGraph::RenderGraph(vk::VulkanContext& ctx) : ctx_(ctx) {}

void RenderGraph::add_pass(RenderPass* pass) { passes_.push_back(pass); }

void RenderGraph::add_output(const std::string& image) { outputs_.push_back(image); }

std::vector<RenderGraph::Node> RenderGraph::sort_and_cull() const {
    std::vector<Node> nodes;
    for (RenderPass* pass : passes_) nodes.push_back({pass, pass->declare()});

    // Walk back from the outputs: a pass lives if it writes an image someone needs.
    // Passes were added in submission order; the last writer before a reader feeds it.
    std::vector<bool> live(nodes.size(), false);
    std::set<std::string> needed(outputs_.begin(), outputs_.end());
    for (size_t i = nodes.size(); i-- > 0;) {
        const PassIO& io = nodes[i].io;
        bool writes_needed = false;
        for (const auto& c : io.color) writes_needed |= needed.count(c.image) > 0;
        if (io.depth) writes_needed |= needed.count(io.depth->image) > 0;
        if (!writes_needed) continue;
        live[i] = true;
        for (const auto& s : io.sampled) needed.insert(s);
        // A pass that loads (does not clear) an attachment depends on its earlier writer.
        for (const auto& c : io.color)
            if (!c.clear) needed.insert(c.image);
        if (io.depth && !io.depth->clear) needed.insert(io.depth->image);
    }
    std::vector<Node> schedule;
    std::set<std::string> written;
    for (size_t i = 0; i < nodes.size(); ++i) {
        if (!live[i]) continue;
        for (const auto& s : nodes[i].io.sampled)
            if (!written.count(s))
                throw std::logic_error("render graph: pass '" + nodes[i].pass->name() + "' reads '" + s +
                                       "' before any pass writes it");
        for (const auto& c : nodes[i].io.color) written.insert(c.image);
        if (nodes[i].io.depth) written.insert(nodes[i].io.depth->image);
        schedule.push_back(nodes[i]);
    }
    for (const auto& out : outputs_)
        if (!written.count(out)) throw std::logic_error("render graph: no pass writes output '" + out + "'");
    return schedule;
}

VkExtent2D RenderGraph::extent_of(const GraphImageDesc& desc) const {
    if (desc.fixed_extent) return *desc.fixed_extent;
    return desc.size == SizeClass::Panel ? extents_.panel : extents_.render_full;
}

VkExtent2D RenderGraph::viewport_of(const Node& node) const {
    if (!node.io.per_view) {
        // Not an eye pass: it renders its whole attachment, whatever the governor's scale.
        if (node.io.depth) return extent_of(node.io.depth->desc);
        if (!node.io.color.empty()) return extent_of(node.io.color.front().desc);
    }
    return node.io.extent == SizeClass::Panel ? extents_.panel_rendered() : extents_.render();
}

void RenderGraph::create_images() {
    descs_.clear();
    usage_.clear();
    auto declare = [this](const std::string& name, const GraphImageDesc& desc, VkImageUsageFlags usage) {
        auto [it, inserted] = descs_.emplace(name, desc);
        const auto fixed = [](const GraphImageDesc& d) {
            return d.fixed_extent ? std::pair{d.fixed_extent->width, d.fixed_extent->height} : std::pair{0u, 0u};
        };
        if (!inserted && (it->second.format != desc.format || it->second.layers != desc.layers ||
                          it->second.size != desc.size || fixed(it->second) != fixed(desc)))
            throw std::logic_error("render graph: image '" + name + "' declared twice differently");
        usage_[name] |= usage;
    };
    for (const Node& node : schedule_) {
        for (const auto& c : node.io.color) declare(c.image, c.desc, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
        if (node.io.depth) declare(node.io.depth->image, node.io.depth->desc, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    }
    for (const Node& node : schedule_)
        for (const auto& s : node.io.sampled) usage_[s] |= VK_IMAGE_USAGE_SAMPLED_BIT;
    for (const auto& out : outputs_) usage_[out] |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;

    images_.clear();
    states_.clear();
    for (const auto& [name, desc] : descs_) {
        images_.emplace(name, vk::Image(ctx_, vk::ImageInfo{desc.format, extent_of(desc), desc.layers, 1,
                                                            usage_[name]}));
        states_[name] = {};
    }
}

void RenderGraph::compile(const FrameExtents& extents, StereoMode mode) {
    extents_ = extents;
    mode_ = mode;
    schedule_ = sort_and_cull();
    create_images();
    for (const Node& node : schedule_) {
        PassSetup setup;
        setup.view_mask = mode == StereoMode::Multiview && node.io.per_view ? 0b11u : 0u;
        for (const auto& c : node.io.color) setup.color_formats.push_back(c.desc.format);
        if (node.io.depth) setup.depth_format = node.io.depth->desc.format;
        for (const auto& s : node.io.sampled) setup.sampled[s] = images_.at(s).view();
        node.pass->prepare(setup);
    }
}

const vk::Image& RenderGraph::image(const std::string& name) const {
    auto it = images_.find(name);
    if (it == images_.end()) throw std::logic_error("render graph: no image '" + name + "'");
    return it->second;
}

std::vector<std::string> RenderGraph::pass_names() const {
    std::vector<std::string> names;
    for (const Node& node : schedule_) names.push_back(node.pass->name());
    return names;
}

void RenderGraph::barrier(VkCommandBuffer cmd, const std::string& name, VkImageLayout layout,
                          VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool discard) {
    ImageState& state = states_.at(name);
    vk::transition(cmd, images_.at(name),
                   {discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout, layout, state.stage, state.access, stage, access});
    state = {layout, stage, access};
}

void RenderGraph::record(VkCommandBuffer cmd, GpuTimer& timer, FramePhase phase) {
    // Every frame rewrites its images; nothing carries over, so the first use discards.
    if (phase != FramePhase::Composite)
        for (auto& [name, state] : states_) state = {};
    for (const Node& node : schedule_) {
        if ((phase == FramePhase::Scene && node.io.late) || (phase == FramePhase::Composite && !node.io.late)) continue;
        for (const auto& s : node.io.sampled)
            barrier(cmd, s, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
                    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false);
        for (const auto& c : node.io.color)
            barrier(cmd, c.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                    VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
                    c.clear.has_value());
        if (node.io.depth)
            barrier(cmd, node.io.depth->image, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
                    VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                    VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
                    node.io.depth->clear.has_value());
        timer.begin(cmd, node.pass->name());
        record_node(cmd, node);
        timer.end(cmd);
    }
    if (phase == FramePhase::Scene) return;
    for (const auto& out : outputs_)
        barrier(cmd, out, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT, false);
}

void RenderGraph::record_node(VkCommandBuffer cmd, const Node& node) {
    const VkExtent2D extent = viewport_of(node);
    VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, extent};
    auto run = [&](std::optional<uint32_t> layer) {
        begin_rendering(cmd, node, extent, layer);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        node.pass->record({cmd, extent, layer.value_or(0)});
        vkCmdEndRendering(cmd);
    };
    if (!node.io.per_view) {
        // One scope per layer (a cascade), each on that layer's view: no multiview and
        // no gl_Layer (which would need an extension), so it is the same in both modes.
        const uint32_t layers = node.io.depth ? node.io.depth->desc.layers
                                              : (node.io.color.empty() ? 1u : node.io.color.front().desc.layers);
        for (uint32_t layer = 0; layer < layers; ++layer) run(layer);
    } else if (mode_ == StereoMode::Multiview) {
        run(std::nullopt);
    } else {
        for (uint32_t eye = 0; eye < 2; ++eye) run(eye);
    }
}

void RenderGraph::begin_rendering(VkCommandBuffer cmd, const Node& node, VkExtent2D extent,
                                  std::optional<uint32_t> layer) {
    auto view_of = [&](const std::string& name) {
        const vk::Image& image = images_.at(name);
        return layer ? image.layer_view(*layer) : image.view();
    };
    std::vector<VkRenderingAttachmentInfo> colors;
    for (const auto& c : node.io.color) {
        VkRenderingAttachmentInfo info{};
        info.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        info.imageView = view_of(c.image);
        info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        info.loadOp = c.clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        if (c.clear) std::copy(c.clear->begin(), c.clear->end(), info.clearValue.color.float32);
        colors.push_back(info);
    }
    VkRenderingAttachmentInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    if (node.io.depth) {
        depth.imageView = view_of(node.io.depth->image);
        depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
        depth.loadOp = node.io.depth->clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        depth.clearValue.depthStencil = {node.io.depth->clear.value_or(0.0f), 0};
    }
    VkRenderingInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.viewMask = layer ? 0u : 0b11u;
    info.colorAttachmentCount = static_cast<uint32_t>(colors.size());
    info.pColorAttachments = colors.data();
    info.pDepthAttachment = node.io.depth ? &depth : nullptr;
    vkCmdBeginRendering(cmd, &info);
}

}  // namespace parallax
