#include "runtime/device_setup.hpp"

#include <cstdlib>
#include <stdexcept>

namespace parallax {

void add_device_flags(CLI::App& command, DeviceFlags& flags) {
    command.add_option("--device", flags.device, "Vulkan device name (substring); default: lavapipe");
    command.add_flag("--validation", flags.validation, "Enable the Khronos validation layer; any message fails the run");
}

vk::ContextOptions context_options(const DeviceFlags& flags) {
    vk::ContextOptions options;
    options.device_name = flags.device;
    const char* env = std::getenv("PARALLAX_VALIDATION");
    options.validation = flags.validation || (env && std::string(env) == "1");
#ifndef NDEBUG
    options.validation = true;  // debug builds always validate
#endif
    return options;
}

void require_silent_validation(const vk::VulkanContext& ctx) {
    if (ctx.validation_message_count() > 0)
        throw std::runtime_error("Vulkan validation reported " + std::to_string(ctx.validation_message_count()) +
                                 " message(s); first: " + ctx.validation_messages().front());
}

}  // namespace parallax
