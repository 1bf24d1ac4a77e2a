#include "render/passes/exposure_pass.hpp"

#include "render/passes/luminance_pass.hpp"
#include "render/vk/pipeline.hpp"
#include "shaders/exposure.comp.spv.h"

namespace parallax {
namespace {

struct ExposurePush {
    uint32_t extent[2];
    float dt_s;
    float tau_brighter_s;
    float tau_darker_s;
    float clip_low;
    float clip_high;
};

constexpr VkDescriptorType kBindings[] = {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE};
constexpr uint32_t kSets = 1;  // rewritten by each compile (the device is idle then)

}  // namespace

ExposurePass::ExposurePass(vk::VulkanContext& ctx, const TonemapEffect& tonemap)
    : tonemap_(tonemap), kernel_(ctx.device(), exposure_comp_spv, kBindings, sizeof(ExposurePush), kSets) {
    set_ = kernel_.new_set();
    nearest_ = vk::make_sampler(ctx.device(), VK_FILTER_NEAREST, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE,
                                VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

PassIO ExposurePass::declare() const {
    PassIO io;
    io.compute = true;
    io.sampled = {"log_luminance"};
    GraphImageDesc desc{VK_FORMAT_R32G32B32A32_SFLOAT, SizeClass::Render, 1, VkExtent2D{1, 1}};
    desc.history = true;  // one adaptation state for both eyes, carried across frames
    io.storage.push_back({"exposure", desc, true});
    return io;
}

void ExposurePass::prepare(const PassSetup& setup) {
    kernel_.write_sampled(set_, 0, setup.sampled.at("log_luminance"), nearest_, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    kernel_.write_storage(set_, 1, setup.storage.at("exposure"));
}

void ExposurePass::record(const PassContext& ctx) {
    const VkExtent2D metered = fraction_of(ctx.render, kLuminanceDivisor);
    const auto clip = tonemap_.clip_percentiles.value_or(std::array<float, 2>{0.0f, 100.0f});
    const ExposurePush push{{metered.width, metered.height},
                            float(time_.dt_s),
                            tonemap_.adaptation.dark_to_bright_s,
                            tonemap_.adaptation.bright_to_dark_s,
                            clip[0] / 100.0f,
                            clip[1] / 100.0f};
    // One workgroup: ComputeKernel::dispatch covers width × height in 8×8 groups.
    kernel_.dispatch(ctx.cmd, set_, &push, 1, 1, 1);
}

}  // namespace parallax
