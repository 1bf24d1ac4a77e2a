#include "render/graph/render_graph.hpp"

#include <algorithm>
#include <cstring>
#include <cmath>
#include <set>
#include <stdexcept>
#include <utility>

#include "render/vk/check.hpp"

namespace parallax {

const char* to_string(StereoMode mode) { return mode == StereoMode::Multiview ? "multiview" : "two_pass"; }

namespace {

VkExtent2D scaled(VkExtent2D full, float scale) {
    auto s = [scale](uint32_t v) { return std::max(1u, static_cast<uint32_t>(std::lround(v * scale))); };
    return {s(full.width), s(full.height)};
}

bool same_desc(const GraphImageDesc& a, const GraphImageDesc& b) {
    const auto fixed = [](const GraphImageDesc& d) {
        return d.fixed_extent ? std::pair{d.fixed_extent->width, d.fixed_extent->height} : std::pair{0u, 0u};
    };
    return a.format == b.format && a.layers == b.layers && a.size == b.size && fixed(a) == fixed(b) &&
           a.divisor == b.divisor && a.mips == b.mips && a.history == b.history;
}

size_t bytes_per_texel(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R8G8B8A8_UNORM:
        case VK_FORMAT_R8G8B8A8_SRGB:
        case VK_FORMAT_R32_SFLOAT:
        case VK_FORMAT_R16G16_SFLOAT: return 4;
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_R32G32_SFLOAT: return 8;
        case VK_FORMAT_R32G32B32A32_SFLOAT: return 16;
        default: throw std::logic_error("render graph: no read-back for this image format");
    }
}

// The multisampled twin of a declared attachment: what a multisampled pass renders into.
std::string msaa_twin(const std::string& image) { return image + "#msaa"; }

// Where an access happens: compute passes read and write in the compute stage; graphics
// passes may sample in the vertex stage too (the flare's depth test, the composite's exposure).
VkPipelineStageFlags2 shader_stage(const PassIO& io) {
    return io.compute ? VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT
                      : VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT;
}

}  // namespace

std::vector<uint32_t> supported_sample_counts(const vk::VulkanContext& ctx) {
    const VkPhysicalDeviceLimits& limits = ctx.properties().limits;
    const VkSampleCountFlags both = limits.framebufferColorSampleCounts & limits.framebufferDepthSampleCounts;
    std::vector<uint32_t> counts;
    for (uint32_t n = 1; n <= 64; n *= 2)
        if (both & n) counts.push_back(n);
    return counts;
}

VkResolveModeFlagBits choose_depth_resolve_mode(VkPhysicalDevice device) {
    VkPhysicalDeviceDepthStencilResolveProperties resolve{};
    resolve.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_STENCIL_RESOLVE_PROPERTIES;
    VkPhysicalDeviceProperties2 props{};
    props.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    props.pNext = &resolve;
    vkGetPhysicalDeviceProperties2(device, &props);
    return (resolve.supportedDepthResolveModes & VK_RESOLVE_MODE_MAX_BIT) ? VK_RESOLVE_MODE_MAX_BIT
                                                                          : VK_RESOLVE_MODE_SAMPLE_ZERO_BIT;
}

const char* to_string(VkResolveModeFlagBits mode) {
    switch (mode) {
        case VK_RESOLVE_MODE_MAX_BIT: return "max";
        case VK_RESOLVE_MODE_MIN_BIT: return "min";
        case VK_RESOLVE_MODE_AVERAGE_BIT: return "average";
        case VK_RESOLVE_MODE_SAMPLE_ZERO_BIT: return "sample_zero";
        default: return "none";
    }
}

VkExtent2D fraction_of(VkExtent2D extent, uint32_t divisor) {
    auto f = [divisor](uint32_t v) { return std::max(1u, (v + divisor - 1) / divisor); };
    return {f(extent.width), f(extent.height)};
}

VkExtent2D FrameExtents::render() const { return scaled(render_full, resolution_scale); }

VkExtent2D FrameExtents::panel_rendered() const {
    return panel_follows_scale ? scaled(panel, resolution_scale) : panel;
}

RenderGraph::RenderGraph(vk::VulkanContext& ctx)
    : ctx_(ctx), depth_resolve_mode_(choose_depth_resolve_mode(ctx.physical_device())) {}

void RenderGraph::add_pass(RenderPass* pass) { passes_.push_back(pass); }

void RenderGraph::replace_pass(const RenderPass* old, RenderPass* now) {
    const auto it = std::find(passes_.begin(), passes_.end(), old);
    if (it == passes_.end()) throw std::logic_error("replace_pass: the pass is not in the graph");
    *it = now;
}

void RenderGraph::add_output(const std::string& image) { outputs_.push_back(image); }

void RenderGraph::add_readback(const std::string& image) { readback_names_.push_back(image); }

void RenderGraph::set_resolution_scale(float scale) {
    if (scale != extents_.resolution_scale) reset_render_history_ = true;
    extents_.resolution_scale = scale;
}

std::vector<uint8_t> RenderGraph::readback(const std::string& image, uint32_t layer) const {
    for (const Readback& r : readbacks_)
        if (r.image == image) {
            const auto* bytes = static_cast<const uint8_t*>(r.buffer.mapped()) + layer * r.layer_bytes;
            return {bytes, bytes + r.layer_bytes};
        }
    throw std::logic_error("render graph: '" + image + "' is not read back");
}

std::vector<RenderGraph::Node> RenderGraph::sort_and_cull() const {
    std::vector<Node> nodes;
    for (RenderPass* pass : passes_) nodes.push_back({pass, pass->declare()});
    std::set<std::string> history;
    for (const Node& node : nodes) {
        for (const auto& c : node.io.color)
            if (c.desc.history) history.insert(c.image);
        for (const auto& w : node.io.storage)
            if (w.desc.history) history.insert(w.image);
    }

    // Walk back from the outputs: a pass lives if it writes an image someone needs.
    // Passes were added in submission order; the last writer before a reader feeds it.
    // A history image read early in the frame is written later (for the next frame), so
    // the walk repeats until the set of needed images stops growing.
    std::vector<bool> live;
    std::set<std::string> needed(outputs_.begin(), outputs_.end());
    needed.insert(readback_names_.begin(), readback_names_.end());
    for (size_t before = ~size_t(0); before != needed.size();) {
        before = needed.size();
        live.assign(nodes.size(), false);
        std::set<std::string> wanted = needed;
        for (size_t i = nodes.size(); i-- > 0;) {
            const PassIO& io = nodes[i].io;
            bool writes_needed = false;
            for (const auto& c : io.color) writes_needed |= wanted.count(c.image) > 0;
            for (const auto& w : io.storage) writes_needed |= wanted.count(w.image) > 0;
            if (io.depth) writes_needed |= wanted.count(io.depth->image) > 0;
            if (!writes_needed) continue;
            live[i] = true;
            for (const auto& r : io.sampled) wanted.insert(r);
            for (const auto& r : io.sampled_mips) wanted.insert(r.image);
            // A pass that loads (does not clear) an attachment depends on its earlier writer.
            for (const auto& c : io.color)
                if (!c.clear) wanted.insert(c.image);
            for (const auto& w : io.storage)
                if (w.keep) wanted.insert(w.image);
            if (io.depth && !io.depth->clear) wanted.insert(io.depth->image);
        }
        for (const auto& name : wanted)
            if (history.count(name)) needed.insert(name);
    }
    std::vector<Node> schedule;
    std::set<std::string> written(history);  // a history image holds the previous frame
    for (size_t i = 0; i < nodes.size(); ++i) {
        if (!live[i]) continue;
        const PassIO& io = nodes[i].io;
        auto check_read = [&](const std::string& image) {
            if (!written.count(image))
                throw std::logic_error("render graph: pass '" + nodes[i].pass->name() + "' reads '" + image +
                                       "' before any pass writes it");
        };
        for (const auto& r : io.sampled) check_read(r);
        for (const auto& r : io.sampled_mips) check_read(r.image);
        if (io.compute && (!io.color.empty() || io.depth))
            throw std::logic_error("render graph: compute pass '" + nodes[i].pass->name() + "' has attachments");
        for (const auto& c : io.color) written.insert(c.image);
        for (const auto& w : io.storage) written.insert(w.image);
        if (io.depth) written.insert(io.depth->image);
        schedule.push_back(nodes[i]);
    }
    for (const auto& out : outputs_)
        if (!written.count(out)) throw std::logic_error("render graph: no pass writes output '" + out + "'");
    return schedule;
}

bool RenderGraph::multisampled(const Node& node) const {
    const PassIO& io = node.io;
    return samples_ > 1 && io.per_view && !io.late && !io.compute && io.depth.has_value();
}

void RenderGraph::declare_multisampled_twins() {
    twins_.clear();
    stored_twins_.clear();
    for (const Node& node : schedule_) {
        if (!multisampled(node)) continue;
        auto twin = [&](const std::string& image, const GraphImageDesc& desc, VkImageUsageFlags usage, bool clears,
                        uint32_t mip) {
            if (desc.mips != 1 || mip != 0 || desc.history)
                throw std::logic_error("render graph: multisampled pass '" + node.pass->name() + "' writes '" + image +
                                       "', which has mips or history");
            const std::string name = msaa_twin(image);
            // Loading a twin needs an earlier multisampled writer, whose samples are then kept.
            if (!clears && !twins_.count(name))
                throw std::logic_error("render graph: multisampled pass '" + node.pass->name() + "' loads '" + image +
                                       "', which no multisampled pass wrote before");
            if (!clears) stored_twins_.insert(name);
            twins_.insert(name);
            descs_.emplace(name, desc);
            usage_[name] |= usage;
        };
        for (const auto& c : node.io.color)
            twin(c.image, c.desc, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, c.clear.has_value(), c.mip);
        twin(node.io.depth->image, node.io.depth->desc, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
             node.io.depth->clear.has_value(), 0);
    }
    // A twin nobody loads lives only inside its pass: transient (lazily allocated memory
    // where the device has it, so a tiler never writes it out). In two-pass the eyes' scopes
    // store their samples for the resolve scope after them.
    if (mode_ == StereoMode::TwoPass) stored_twins_ = twins_;
    for (const auto& name : twins_)
        if (!stored_twins_.count(name)) usage_[name] |= VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
}

std::vector<std::string> RenderGraph::multisampled_passes() const {
    std::vector<std::string> names;
    for (const Node& node : schedule_)
        if (multisampled(node)) names.push_back(node.pass->name());
    return names;
}

bool RenderGraph::transient_lazily_allocated() const {
    bool any = false;
    for (const auto& name : twins_) any |= images_.at(name).lazily_allocated();
    return any;
}

VkExtent2D RenderGraph::extent_of(const GraphImageDesc& desc) const {
    if (desc.fixed_extent) return *desc.fixed_extent;
    return fraction_of(desc.size == SizeClass::Panel ? extents_.panel : extents_.render_full, desc.divisor);
}

VkExtent2D RenderGraph::viewport_of(const Node& node) const {
    if (!node.io.per_view) {
        // Not an eye pass: it renders its whole attachment, whatever the governor's scale.
        if (node.io.depth) return extent_of(node.io.depth->desc);
        if (!node.io.color.empty()) {
            const ColorWrite& c = node.io.color.front();
            return fraction_of(extent_of(c.desc), 1u << c.mip);
        }
    }
    // An eye pass into fixed-size images (a foveated frame's inset) renders all of them:
    // the governor's scale is not theirs.
    if (!node.io.color.empty() && node.io.color.front().desc.fixed_extent) {
        const ColorWrite& c = node.io.color.front();
        return fraction_of(*c.desc.fixed_extent, 1u << c.mip);
    }
    const VkExtent2D base = node.io.extent == SizeClass::Panel ? extents_.panel_rendered() : extents_.render();
    if (node.io.color.empty()) return base;
    // A fraction image (or one level of a chain) renders the same fraction of the scaled size.
    const ColorWrite& c = node.io.color.front();
    return fraction_of(base, c.desc.divisor << c.mip);
}

void RenderGraph::create_images() {
    descs_.clear();
    usage_.clear();
    auto declare = [this](const std::string& name, const GraphImageDesc& desc, VkImageUsageFlags usage) {
        auto [it, inserted] = descs_.emplace(name, desc);
        if (!inserted && !same_desc(it->second, desc))
            throw std::logic_error("render graph: image '" + name + "' declared twice differently");
        usage_[name] |= usage;
        // History images are cleared by the graph after a reset.
        if (desc.history) usage_[name] |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    };
    for (const Node& node : schedule_) {
        for (const auto& c : node.io.color) declare(c.image, c.desc, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT);
        for (const auto& w : node.io.storage) declare(w.image, w.desc, VK_IMAGE_USAGE_STORAGE_BIT);
        if (node.io.depth) declare(node.io.depth->image, node.io.depth->desc, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
    }
    for (const Node& node : schedule_) {
        for (const auto& r : node.io.sampled) usage_[r] |= VK_IMAGE_USAGE_SAMPLED_BIT;
        for (const auto& r : node.io.sampled_mips) usage_[r.image] |= VK_IMAGE_USAGE_SAMPLED_BIT;
    }
    for (const auto& out : outputs_) usage_[out] |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    for (const auto& out : readback_names_) usage_[out] |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    declare_multisampled_twins();

    images_.clear();
    states_.clear();
    mip_array_views_.clear();
    mip_layer_views_.clear();
    for (const auto& [name, desc] : descs_) {
        const vk::Image& image =
            images_.emplace(name, vk::Image(ctx_, vk::ImageInfo{desc.format, extent_of(desc), desc.layers, desc.mips,
                                                                usage_[name]},
                                            twins_.count(name) ? VkSampleCountFlagBits(samples_) : VK_SAMPLE_COUNT_1_BIT))
                .first->second;
        states_[name].assign(desc.mips, ImageState{});
        if (desc.mips > 1) make_mip_views(name, image);
    }
    readbacks_.clear();
    for (const auto& name : readback_names_) {
        const GraphImageDesc& desc = descs_.at(name);
        const VkExtent2D e = extent_of(desc);
        const size_t layer_bytes = size_t(e.width) * e.height * bytes_per_texel(desc.format);
        readbacks_.push_back({name, vk::Buffer(ctx_, layer_bytes * desc.layers, VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                               vk::MemoryUse::HostVisible),
                              layer_bytes});
        std::memset(readbacks_.back().buffer.mapped(), 0, layer_bytes * desc.layers);
    }
    reset_all_history_ = true;
}

void RenderGraph::make_mip_views(const std::string& name, const vk::Image& image) {
    VkDevice device = ctx_.device();
    const vk::ImageInfo& info = image.info();
    auto view = [&](uint32_t mip, uint32_t first_layer, uint32_t layers) {
        VkImageViewCreateInfo create{};
        create.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
        create.image = image.get();
        create.viewType = layers > 1 || info.layers > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
        create.format = info.format;
        create.subresourceRange = {image.aspect(), mip, 1, first_layer, layers};
        VkImageView handle;
        PX_VK(vkCreateImageView(device, &create, nullptr, &handle));
        return vk::Handle<VkImageView>(handle, [device](VkImageView v) { vkDestroyImageView(device, v, nullptr); });
    };
    auto& arrays = mip_array_views_[name];
    auto& layers = mip_layer_views_[name];
    layers.resize(info.mip_levels);
    for (uint32_t mip = 0; mip < info.mip_levels; ++mip) {
        arrays.push_back(view(mip, 0, info.layers));
        for (uint32_t layer = 0; layer < info.layers; ++layer) layers[mip].push_back(view(mip, layer, 1));
    }
}

void RenderGraph::compile(const FrameExtents& extents, StereoMode mode, uint32_t samples) {
    const std::vector<uint32_t> counts = supported_sample_counts(ctx_);
    if (std::find(counts.begin(), counts.end(), samples) == counts.end())
        throw std::logic_error("render graph: " + std::to_string(samples) + " samples per pixel are not supported");
    extents_ = extents;
    mode_ = mode;
    samples_ = samples;
    reset_render_history_ = false;
    schedule_ = sort_and_cull();
    create_images();
    for (const Node& node : schedule_) {
        PassSetup setup;
        setup.view_mask = mode == StereoMode::Multiview && node.io.per_view && !node.io.compute ? 0b11u : 0u;
        setup.samples = multisampled(node) ? VkSampleCountFlagBits(samples_) : VK_SAMPLE_COUNT_1_BIT;
        for (const auto& c : node.io.color) setup.color_formats.push_back(c.desc.format);
        if (node.io.depth) setup.depth_format = node.io.depth->desc.format;
        for (const auto& r : node.io.sampled) setup.sampled[r] = images_.at(r).view();
        for (const auto& w : node.io.storage) setup.storage[w.image] = attachment_view(w.image, w.mip, std::nullopt);
        for (const auto& r : node.io.sampled_mips)
            if (!setup.mip_views.count(r.image))
                for (uint32_t mip = 0; mip < descs_.at(r.image).mips; ++mip)
                    setup.mip_views[r.image].push_back(attachment_view(r.image, mip, std::nullopt));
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

VkImageView RenderGraph::attachment_view(const std::string& name, uint32_t mip, std::optional<uint32_t> layer) const {
    if (descs_.at(name).mips == 1) {
        const vk::Image& image = images_.at(name);
        return layer ? image.layer_view(*layer) : image.view();
    }
    return layer ? mip_layer_views_.at(name)[mip][*layer].get() : mip_array_views_.at(name)[mip].get();
}

void RenderGraph::barrier(VkCommandBuffer cmd, const std::string& name, VkImageLayout layout,
                          VkPipelineStageFlags2 stage, VkAccessFlags2 access, bool discard, uint32_t mip,
                          uint32_t count) {
    std::vector<ImageState>& states = states_.at(name);
    const vk::Image& image = images_.at(name);
    const uint32_t end = count == ~0u ? uint32_t(states.size()) : mip + count;
    for (uint32_t level = mip; level < end; ++level) {
        ImageState& state = states[level];
        vk::transition(cmd, image.get(), {image.aspect(), level, 1, 0, image.info().layers},
                       {discard ? VK_IMAGE_LAYOUT_UNDEFINED : state.layout, layout, state.stage, state.access, stage,
                        access});
        state = {layout, stage, access};
    }
}

void RenderGraph::barriers_for(VkCommandBuffer cmd, const Node& node) {
    const PassIO& io = node.io;
    const VkPipelineStageFlags2 stage = shader_stage(io);
    for (const auto& r : io.sampled)
        barrier(cmd, r, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, stage, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT, false);
    for (const auto& r : io.sampled_mips)
        barrier(cmd, r.image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, stage, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
                false, r.mip, 1);
    for (const auto& w : io.storage)
        barrier(cmd, w.image, VK_IMAGE_LAYOUT_GENERAL, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                !w.keep && !w.desc.history, w.mip, 1);
    attachment_barriers(cmd, node);
}

void RenderGraph::attachment_barriers(VkCommandBuffer cmd, const Node& node) {
    const PassIO& io = node.io;
    const bool ms = multisampled(node);
    constexpr VkPipelineStageFlags2 kColorStage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
    constexpr VkAccessFlags2 kColorAccess = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT;
    constexpr VkPipelineStageFlags2 kDepthStage =
        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
    constexpr VkAccessFlags2 kDepthAccess =
        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT;
    for (const auto& c : io.color) {
        // Multisampled: the pass draws into the twin; the resolve overwrites the declared
        // image (its old contents are not needed), in the colour-output stage.
        if (ms) barrier(cmd, msaa_twin(c.image), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage, kColorAccess,
                        c.clear.has_value());
        barrier(cmd, c.image, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, kColorStage, kColorAccess,
                ms || c.clear.has_value(), c.mip, 1);
    }
    if (!io.depth) return;
    if (ms) {
        barrier(cmd, msaa_twin(io.depth->image), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStage, kDepthAccess,
                io.depth->clear.has_value());
        // Resolves of depth also run in the colour-output stage with colour-attachment access.
        barrier(cmd, io.depth->image, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kColorStage | kDepthStage,
                kColorAccess | kDepthAccess, true);
    } else {
        barrier(cmd, io.depth->image, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, kDepthStage, kDepthAccess,
                io.depth->clear.has_value());
    }
}

void RenderGraph::clear_history(VkCommandBuffer cmd) {
    for (const auto& [name, desc] : descs_) {
        if (!desc.history) continue;
        const bool follows_scale = !desc.fixed_extent;
        if (!reset_all_history_ && !(reset_render_history_ && follows_scale)) continue;
        barrier(cmd, name, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_2_CLEAR_BIT,
                VK_ACCESS_2_TRANSFER_WRITE_BIT, true);
        const vk::Image& image = images_.at(name);
        const VkImageSubresourceRange range{image.aspect(), 0, desc.mips, 0, desc.layers};
        if (vk::is_depth_format(desc.format)) {
            const VkClearDepthStencilValue zero{0.0f, 0};
            vkCmdClearDepthStencilImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        } else {
            const VkClearColorValue zero{};
            vkCmdClearColorImage(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &range);
        }
    }
    reset_all_history_ = reset_render_history_ = false;
}

void RenderGraph::copy_readbacks(VkCommandBuffer cmd, const Node& node) {
    for (Readback& r : readbacks_) {
        bool written = false;
        for (const auto& c : node.io.color) written |= c.image == r.image;
        for (const auto& w : node.io.storage) written |= w.image == r.image;
        if (!written) continue;
        barrier(cmd, r.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT, false, 0, 1);
        const vk::Image& image = images_.at(r.image);
        VkBufferImageCopy copy{};
        copy.imageSubresource = {image.aspect(), 0, 0, image.info().layers};
        copy.imageExtent = {image.info().extent.width, image.info().extent.height, 1};
        vkCmdCopyImageToBuffer(cmd, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, r.buffer.get(), 1, &copy);
        // The host reads it after the fence; a memory barrier makes the copy visible there.
        VkMemoryBarrier2 host{};
        host.sType = VK_STRUCTURE_TYPE_MEMORY_BARRIER_2;
        host.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
        host.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
        host.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        host.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dep{};
        dep.sType = VK_STRUCTURE_TYPE_DEPENDENCY_INFO;
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &host;
        vkCmdPipelineBarrier2(cmd, &dep);
    }
}

void RenderGraph::record(VkCommandBuffer cmd, GpuTimer& timer, FramePhase phase, PassStatistics* counters) {
    if (phase != FramePhase::Composite) {
        // Every frame rewrites its images, so their first use discards, except the history
        // images, which carry the previous frame (or are cleared after a reset).
        for (auto& [name, states] : states_)
            if (!descs_.at(name).history) std::fill(states.begin(), states.end(), ImageState{});
        clear_history(cmd);
    }
    for (const Node& node : schedule_) {
        if ((phase == FramePhase::Scene && node.io.late) || (phase == FramePhase::Composite && !node.io.late)) continue;
        barriers_for(cmd, node);
        timer.begin(cmd, node.pass->name());
        if (counters) counters->begin(cmd, node.pass->name());
        record_node(cmd, node);
        if (counters) counters->end(cmd);
        timer.end(cmd);
        copy_readbacks(cmd, node);
    }
    if (phase == FramePhase::Scene) return;
    for (const auto& out : outputs_)
        barrier(cmd, out, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT, false);
}

void RenderGraph::record_node(VkCommandBuffer cmd, const Node& node) {
    const VkExtent2D extent = viewport_of(node);
    if (node.io.compute) {
        node.pass->record({cmd, extent, 0, extents_.render()});
        return;
    }
    VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    VkRect2D scissor{{0, 0}, extent};
    auto run = [&](std::optional<uint32_t> layer) {
        begin_rendering(cmd, node, extent, layer);
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
        node.pass->record({cmd, extent, layer.value_or(0), extents_.render()});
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
        if (multisampled(node)) resolve_both_eyes(cmd, node, extent);
    }
}

void RenderGraph::resolve_both_eyes(VkCommandBuffer cmd, const Node& node, VkExtent2D extent) {
    // The eyes' scopes stored their samples; this scope loads them (all layers) and resolves.
    for (const auto& c : node.io.color)
        barrier(cmd, msaa_twin(c.image), VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
                VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT, false);
    barrier(cmd, msaa_twin(node.io.depth->image), VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL,
            VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT |
                VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
            VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
            false);
    begin_rendering(cmd, node, extent, std::nullopt, Scope::ResolveOnly);
    vkCmdEndRendering(cmd);
}

void RenderGraph::begin_rendering(VkCommandBuffer cmd, const Node& node, VkExtent2D extent,
                                  std::optional<uint32_t> layer, Scope scope) {
    const bool ms = multisampled(node);
    // Multisampled: render into the twin and resolve into the declared image, at the end of
    // the multiview scope, or in two-pass in a scope of its own after both eyes' (see
    // resolve_both_eyes in the header): there the eyes' scopes store the samples.
    const bool resolve = ms && (mode_ == StereoMode::Multiview || scope == Scope::ResolveOnly);
    auto target = [&](VkRenderingAttachmentInfo& info, const std::string& image, uint32_t mip, VkImageLayout layout,
                      VkResolveModeFlagBits mode) {
        info.imageLayout = layout;
        info.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        if (!ms) {
            info.imageView = attachment_view(image, mip, layer);
            return;
        }
        const std::string twin = msaa_twin(image);
        info.imageView = attachment_view(twin, 0, layer);
        if (!stored_twins_.count(twin)) info.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        if (!resolve) return;
        info.resolveMode = mode;
        info.resolveImageView = attachment_view(image, mip, layer);
        info.resolveImageLayout = layout;
    };
    const bool load_only = scope == Scope::ResolveOnly;
    std::vector<VkRenderingAttachmentInfo> colors;
    for (const auto& c : node.io.color) {
        VkRenderingAttachmentInfo info{};
        info.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
        // The graph's colour formats are float or UNORM: the average is the pixel's coverage-weighted colour.
        target(info, c.image, c.mip, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_RESOLVE_MODE_AVERAGE_BIT);
        info.loadOp = c.clear && !load_only ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        if (c.clear) std::copy(c.clear->begin(), c.clear->end(), info.clearValue.color.float32);
        colors.push_back(info);
    }
    VkRenderingAttachmentInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    if (node.io.depth) {
        target(depth, node.io.depth->image, 0, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, depth_resolve_mode_);
        depth.loadOp = node.io.depth->clear && !load_only ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
        depth.clearValue.depthStencil = {node.io.depth->clear.value_or(0.0f), 0};
    }
    VkRenderingInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
    info.renderArea = {{0, 0}, extent};
    // A resolve-only scope covers both layers without multiview (its views are the arrays).
    info.layerCount = load_only ? 2u : 1u;
    info.viewMask = layer || load_only ? 0u : 0b11u;
    info.colorAttachmentCount = static_cast<uint32_t>(colors.size());
    info.pColorAttachments = colors.data();
    info.pDepthAttachment = node.io.depth ? &depth : nullptr;
    vkCmdBeginRendering(cmd, &info);
}

}  // namespace parallax
