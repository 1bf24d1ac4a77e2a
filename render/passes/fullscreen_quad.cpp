#include "render/passes/fullscreen_quad.hpp"

#include <array>

namespace parallax {

namespace {
constexpr uint32_t kVertices = 6;
constexpr std::array<float, 2 * kVertices> kCorners{0, 0, 1, 0, 0, 1, 1, 0, 1, 1, 0, 1};
}  // namespace

FullscreenQuad::FullscreenQuad(vk::VulkanContext& ctx)
    : corners_(vk::upload_buffer(ctx, kCorners.data(), sizeof(kCorners), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT)) {}

void FullscreenQuad::describe(vk::GraphicsPipelineDesc& desc) {
    desc.vertex_bindings = {{0, 2 * sizeof(float), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.vertex_attributes = {{0, 0, VK_FORMAT_R32G32_SFLOAT, 0}};
}

void FullscreenQuad::draw(VkCommandBuffer cmd) const {
    const VkBuffer buffer = corners_.get();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
    vkCmdDraw(cmd, kVertices, 1, 0, 0);
}

}  // namespace parallax
