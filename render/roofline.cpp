#include "render/roofline.hpp"

#include <algorithm>
#include <stdexcept>

#include "render/graph/gpu_timer.hpp"
#include "render/passes/fullscreen_quad.hpp"
#include "render/vk/buffer.hpp"
#include "render/vk/image.hpp"
#include "render/vk/pipeline.hpp"
#include "render/vk/vulkan_context.hpp"

#include "shaders/fullscreen.vert.spv.h"
#include "shaders/roofline_depth.vert.spv.h"
#include "shaders/roofline_fetch.frag.spv.h"

namespace parallax {
namespace {

constexpr uint32_t kViewMask = 0b11;  // both eyes, as the frame's passes
constexpr uint32_t kFetchCounts[] = {1, 3, 8};
constexpr VkFormat kRgba8 = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kRgba16f = VK_FORMAT_R16G16B16A16_SFLOAT;

// Submits `record` (one timed scope) warm-up + `repeats` times; the fastest GPU time. The
// best of N, not the median: a bound is what the device can do, and on a shared machine
// every slower repeat is another process's time.
template <typename Fn>
double timed_best(vk::VulkanContext& ctx, uint32_t repeats, Fn&& record) {
    GpuTimer timer(ctx, 1);
    std::vector<double> ms;
    for (uint32_t i = 0; i <= repeats; ++i) {
        ctx.submit_and_wait([&](VkCommandBuffer cmd) {
            timer.reset(cmd);
            record(cmd, timer);
        });
        const std::vector<PassTime> times = timer.read();
        if (i > 0 && !times.empty()) ms.push_back(times.front().gpu_ms);  // the first is the warm-up
    }
    return *std::min_element(ms.begin(), ms.end());
}

void set_viewport(VkCommandBuffer cmd, VkExtent2D extent, VkCullModeFlags cull) {
    const VkViewport viewport{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
    const VkRect2D scissor{{0, 0}, extent};
    vkCmdSetViewport(cmd, 0, 1, &viewport);
    vkCmdSetScissor(cmd, 0, 1, &scissor);
    vkCmdSetCullMode(cmd, cull);
}

VkRenderingInfo rendering_info(VkExtent2D extent, const VkRenderingAttachmentInfo* color,
                               const VkRenderingAttachmentInfo* depth) {
    VkRenderingInfo info{};
    info.sType = VK_STRUCTURE_TYPE_RENDERING_INFO;
    info.renderArea = {{0, 0}, extent};
    info.layerCount = 1;
    info.viewMask = kViewMask;
    info.colorAttachmentCount = color ? 1 : 0;
    info.pColorAttachments = color;
    info.pDepthAttachment = depth;
    return info;
}

}  // namespace

TexelClass texel_class(VkFormat format) {
    switch (format) {
        case VK_FORMAT_R16G16B16A16_SFLOAT:
        case VK_FORMAT_R16G16B16A16_UNORM:
        case VK_FORMAT_R32G32_SFLOAT: return TexelClass::Rgba16f;
        default: return TexelClass::Rgba8;  // 4-byte texels; wider ones are not fetched per pixel here
    }
}

void add_fetches(FetchMix& mix, VkFormat format, uint32_t bilinear_fetches) {
    (texel_class(format) == TexelClass::Rgba16f ? mix.rgba16f : mix.rgba8) += bilinear_fetches;
}

FetchLine fit_line(std::map<uint32_t, double> measured_ms) {
    FetchLine line;
    line.measured_ms = std::move(measured_ms);
    double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (const auto& [k, ms] : line.measured_ms) {
        n += 1;
        sx += k;
        sy += ms;
        sxx += double(k) * k;
        sxy += k * ms;
    }
    const double denominator = n * sxx - sx * sx;
    if (n < 2 || denominator <= 0.0) throw std::logic_error("fit_line: needs two different fetch counts");
    line.per_fetch_ms = (n * sxy - sx * sy) / denominator;
    line.fixed_ms = (sy - line.per_fetch_ms * sx) / n;
    return line;
}

double FullscreenCosts::bound_ms(const FetchMix& mix) const {
    // The measured trivial pass, not the line's intercept: the floor of any fullscreen
    // pass; each fetch adds the fitted slope (never below zero: a fetch is never free
    // of cost, a negative slope would be noise).
    return trivial_ms + mix.rgba8 * std::max(0.0, rgba8.per_fetch_ms) +
           mix.rgba16f * std::max(0.0, rgba16f.per_fetch_ms);
}

Roofline::Roofline(vk::VulkanContext& ctx, uint32_t repeats) : ctx_(ctx), repeats_(std::max(1u, repeats)) {}

double Roofline::fullscreen_ms(VkExtent2D extent, VkFormat target_format, VkFormat source_format, uint32_t fetches) {
    VkDevice device = ctx_.device();
    vk::Image target(ctx_, vk::ImageInfo{target_format, extent, 2, 1, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
    vk::Image source(ctx_, vk::ImageInfo{source_format, extent, 2, 1,
                                         VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT});
    vk::clear_to_readable(ctx_, source.get(), {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 2}, {{0.25f, 0.5f, 0.75f, 1.0f}});
    const vk::DescriptorBinding bindings[] = {{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1}};
    auto set_layout = vk::make_set_layout(device, bindings);
    auto pool = vk::make_descriptor_pool(device, bindings, 1);
    VkDescriptorSet set = vk::allocate_set(device, pool, set_layout);
    auto sampler = vk::make_sampler(device, VK_FILTER_LINEAR, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                    VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
    vk::write_image_descriptor(device, set, 0, 0, source.view(), sampler);
    const VkDescriptorSetLayout sets[] = {set_layout};
    auto layout = vk::make_pipeline_layout(device, sets, 0);

    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = fullscreen_vert_spv;
    desc.fragment_spirv = roofline_fetch_frag_spv;
    desc.layout = layout;
    desc.color_formats = {target_format};
    desc.view_mask = kViewMask;
    desc.specialization = {fetches};
    FullscreenQuad::describe(desc);
    auto pipeline = vk::make_graphics_pipeline(device, desc);
    const FullscreenQuad quad(ctx_);

    VkRenderingAttachmentInfo color{};
    color.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    color.imageView = target.view();
    color.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    color.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every pixel is written
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    const VkRenderingInfo info = rendering_info(extent, &color, nullptr);
    return timed_best(ctx_, repeats_, [&](VkCommandBuffer cmd, GpuTimer& timer) {
        vk::transition(cmd, target,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                        VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT, VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT});
        timer.begin(cmd, "fullscreen");
        vkCmdBeginRendering(cmd, &info);
        set_viewport(cmd, extent, VK_CULL_MODE_NONE);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
        quad.draw(cmd);
        vkCmdEndRendering(cmd);
        timer.end(cmd);
    });
}

FullscreenCosts Roofline::measure_fullscreen(VkExtent2D extent, VkFormat target) {
    FullscreenCosts costs;
    costs.extent = extent;
    costs.target = target;
    costs.trivial_ms = fullscreen_ms(extent, target, kRgba8, 0);
    for (auto [line, source] : {std::pair{&costs.rgba8, kRgba8}, std::pair{&costs.rgba16f, kRgba16f}}) {
        std::map<uint32_t, double> measured{{0u, costs.trivial_ms}};
        for (uint32_t k : kFetchCounts) measured[k] = fullscreen_ms(extent, target, source, k);
        *line = fit_line(std::move(measured));
    }
    return costs;
}

DepthOnlyCost Roofline::measure_depth_only(const Triangles& triangles, const std::array<glm::mat4, 2>& view_projection,
                                           VkExtent2D extent) {
    DepthOnlyCost cost;
    cost.extent = extent;
    cost.triangles = triangles.count();
    if (cost.triangles == 0) return cost;  // nothing drawn: no cost
    VkDevice device = ctx_.device();
    vk::Image depth_image(ctx_, vk::ImageInfo{VK_FORMAT_D32_SFLOAT, extent, 2, 1,
                                              VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT});
    vk::Buffer vertices = vk::upload_buffer(ctx_, triangles.positions.data(),
                                            triangles.positions.size() * sizeof(glm::vec3),
                                            VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    auto layout = vk::make_pipeline_layout(device, {}, sizeof(view_projection));
    vk::GraphicsPipelineDesc desc;
    desc.vertex_spirv = roofline_depth_vert_spv;
    desc.layout = layout;
    desc.vertex_bindings = {{0, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0}};
    desc.depth_format = VK_FORMAT_D32_SFLOAT;
    desc.depth_test = true;
    desc.depth_write = true;
    desc.depth_compare = VK_COMPARE_OP_GREATER;  // reverse-Z, as the forward pass
    desc.view_mask = kViewMask;
    auto pipeline = vk::make_graphics_pipeline(device, desc);

    VkRenderingAttachmentInfo depth{};
    depth.sType = VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO;
    depth.imageView = depth_image.view();
    depth.imageLayout = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    depth.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    depth.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: far = 0
    const VkRenderingInfo info = rendering_info(extent, nullptr, &depth);
    const VkBuffer buffer = vertices.get();
    cost.ms = timed_best(ctx_, repeats_, [&](VkCommandBuffer cmd, GpuTimer& timer) {
        vk::transition(cmd, depth_image,
                       {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL, VK_PIPELINE_STAGE_2_NONE, 0,
                        VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
                        VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT});
        timer.begin(cmd, "depth_only");
        vkCmdBeginRendering(cmd, &info);
        set_viewport(cmd, extent, VK_CULL_MODE_BACK_BIT);
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
        vkCmdPushConstants(cmd, layout, vk::kGraphicsStages, 0, sizeof(view_projection), view_projection.data());
        const VkDeviceSize offset = 0;
        vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
        vkCmdDraw(cmd, 3 * cost.triangles, 1, 0, 0);
        vkCmdEndRendering(cmd);
        timer.end(cmd);
    });
    return cost;
}

namespace {

// The bound's construction in words, for the JSON and the docs.
std::string describe(const PassWork& pass) {
    std::string text = pass.triangles ? "triangles depth-only + fullscreen" : "fullscreen";
    text += " " + std::to_string(pass.extent.width) + "x" + std::to_string(pass.extent.height) + " x2";
    auto fetches = [](uint32_t n, const char* format) {
        return " + " + std::to_string(n) + " " + format + (n == 1 ? " fetch" : " fetches");
    };
    if (pass.fetches.rgba8 > 0) text += fetches(pass.fetches.rgba8, "RGBA8");
    if (pass.fetches.rgba16f > 0) text += fetches(pass.fetches.rgba16f, "RGBA16F");
    return text + " per pixel";
}

}  // namespace

RooflineResult measure_roofline(vk::VulkanContext& ctx, const RooflineWork& work, uint32_t repeats) {
    Roofline roofline(ctx, repeats);
    RooflineResult result;
    const bool any_triangles = std::any_of(work.passes.begin(), work.passes.end(),
                                           [](const PassWork& p) { return p.triangles; });
    if (any_triangles) result.depth_only = roofline.measure_depth_only(work.triangles, work.view_projection, work.render);
    for (const PassWork& pass : work.passes) {
        auto same = [&](const FullscreenCosts& c) {
            return c.extent.width == pass.extent.width && c.extent.height == pass.extent.height && c.target == pass.target;
        };
        auto costs = std::find_if(result.fullscreen.begin(), result.fullscreen.end(), same);
        if (costs == result.fullscreen.end()) {
            result.fullscreen.push_back(roofline.measure_fullscreen(pass.extent, pass.target));
            costs = result.fullscreen.end() - 1;
        }
        PassBound bound;
        bound.construction = describe(pass);
        bound.bound_ms = costs->bound_ms(pass.fetches) + (pass.triangles ? result.depth_only.ms : 0.0);
        result.bounds[pass.pass] = bound;
    }
    return result;
}

}  // namespace parallax
