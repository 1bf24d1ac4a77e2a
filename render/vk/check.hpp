#pragma once
// Vulkan results are checked at the call; a failure is a device/internal error (exit 1).
#include <stdexcept>
#include <string>

#include <vulkan/vulkan.h>

namespace parallax::vk {

class VulkanError : public std::runtime_error {
public:
    VulkanError(const char* call, VkResult result)
        : std::runtime_error(std::string(call) + " failed: VkResult " + std::to_string(result)) {}
};

inline void check(VkResult result, const char* call) {
    if (result != VK_SUCCESS) throw VulkanError(call, result);
}

}  // namespace parallax::vk

#define PX_VK(call) ::parallax::vk::check((call), #call)
