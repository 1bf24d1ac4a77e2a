#pragma once
// Two triangles that exactly cover a viewport, as a six-vertex buffer of corners in uv
// ((0,0) top-left, (1,1) bottom-right), read by shaders/fullscreen.vert and
// shaders/distortion.vert at location 0.
//
// Why not the usual one oversized triangle from gl_VertexIndex: that triangle reaches past
// the viewport, so the rasteriser clips it, and lavapipe (Mesa 22.3) mishandles clipped
// primitives under multiview: view 0 is drawn with the vertex outputs of view 1 and view 1
// is not drawn at all (docs/rendering.md, "Multiview on lavapipe"). A quad inside the
// viewport is never clipped, so both views are right; every pixel is still shaded once.
#include "render/vk/buffer.hpp"
#include "render/vk/pipeline.hpp"

namespace parallax {

class FullscreenQuad {
public:
    explicit FullscreenQuad(vk::VulkanContext& ctx);

    // Adds binding 0 / location 0 (vec2 corner) to a pipeline that draws it.
    static void describe(vk::GraphicsPipelineDesc& desc);
    // Binds the corners and draws the quad (one instance; each view of a multiview scope).
    void draw(VkCommandBuffer cmd) const;

private:
    vk::Buffer corners_;
};

}  // namespace parallax
