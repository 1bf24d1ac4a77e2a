#pragma once
// Device flags every rendering command takes (--device, --validation), and the rule that
// a run with validation on fails (exit 1) if the layer said anything.
#include <string>

#include <CLI/CLI.hpp>

#include "render/vk/vulkan_context.hpp"

namespace parallax {

struct DeviceFlags {
    std::string device;
    bool validation = false;
};

void add_device_flags(CLI::App& command, DeviceFlags& flags);
// PARALLAX_VALIDATION=1 in the environment turns validation on too (tests set it).
vk::ContextOptions context_options(const DeviceFlags& flags);
void require_silent_validation(const vk::VulkanContext& ctx);

}  // namespace parallax
