#pragma once
// The Vulkan instance, the chosen physical device, one graphics queue and its command
// pool. Validation, when on, counts every message so that callers (tests, the CLI) can
// fail on any of them.
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace parallax::vk {

struct ContextOptions {
    bool validation = false;
    std::string device_name;  // substring of the device name; empty = lavapipe, else the first
    // Extra extensions, e.g. a window's surface extensions (glfwGetRequiredInstanceExtensions)
    // and VK_KHR_swapchain. Empty: a headless context, as every offline command uses.
    std::vector<const char*> instance_extensions;
    std::vector<const char*> device_extensions;
};

class VulkanContext {
public:
    explicit VulkanContext(const ContextOptions& options);
    ~VulkanContext();
    VulkanContext(const VulkanContext&) = delete;
    VulkanContext& operator=(const VulkanContext&) = delete;

    VkInstance instance() const { return instance_; }
    VkPhysicalDevice physical_device() const { return physical_; }
    VkDevice device() const { return device_; }
    VkQueue queue() const { return queue_; }
    uint32_t queue_family() const { return queue_family_; }
    VkCommandPool command_pool() const { return command_pool_; }
    const VkPhysicalDeviceProperties& properties() const { return properties_; }
    std::string device_name() const { return properties_.deviceName; }
    // Nanoseconds per timestamp tick.
    double timestamp_period_ns() const { return properties_.limits.timestampPeriod; }
    // Pipeline-statistics queries (shader invocations per pass): enabled when offered
    // (lavapipe does); render/graph/pass_statistics.cpp needs them.
    bool pipeline_statistics() const { return pipeline_statistics_; }

    uint32_t memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;
    // Whether some memory type of `type_bits` has all of `flags` (lazily allocated memory
    // for transient attachments is optional: lavapipe has none).
    bool has_memory_type(uint32_t type_bits, VkMemoryPropertyFlags flags) const;

    bool validation_enabled() const { return validation_; }
    uint32_t validation_message_count() const { return validation_messages_.load(); }
    std::vector<std::string> validation_messages() const;
    void record_validation_message(const char* message);

    // Records with `record`, submits, and waits: uploads, readbacks and one-off frames.
    template <typename Fn>
    void submit_and_wait(Fn&& record) {
        VkCommandBuffer cmd = begin_one_shot();
        record(cmd);
        end_one_shot(cmd);
    }
    VkCommandBuffer begin_one_shot();
    void end_one_shot(VkCommandBuffer cmd);

private:
    void create_instance(const std::vector<const char*>& extra_extensions);
    void pick_physical_device(const std::string& wanted);
    void create_device(const std::vector<const char*>& extensions);

    bool validation_ = false;
    bool pipeline_statistics_ = false;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    VkPhysicalDevice physical_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties properties_{};
    VkPhysicalDeviceMemoryProperties memory_{};
    VkDevice device_ = VK_NULL_HANDLE;
    uint32_t queue_family_ = 0;
    VkQueue queue_ = VK_NULL_HANDLE;
    VkCommandPool command_pool_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;

    std::atomic<uint32_t> validation_messages_{0};
    mutable std::mutex messages_mutex_;
    std::vector<std::string> messages_;
};

// Lists the names of the Vulkan devices present (for --device and error messages).
std::vector<std::string> list_device_names();

}  // namespace parallax::vk
