#include "render/passes/motion_tiles_pass.hpp"

#include "render/passes/velocity_pass.hpp"
#include "shaders/motion_neighbours.frag.spv.h"
#include "shaders/motion_tiles.frag.spv.h"

namespace parallax {
namespace {

GraphImageDesc tile_desc() {
    GraphImageDesc desc{kMotionTileFormat, SizeClass::Render, 2};
    desc.divisor = kMotionTile;
    return desc;
}

}  // namespace

MotionTilesPass::MotionTilesPass(vk::VulkanContext& ctx, const FrameResources& frame)
    : FullscreenPass(ctx, frame, motion_tiles_frag_spv,
                     FullscreenConfig{{FullscreenInput{kObjectVelocityImage, VK_NULL_HANDLE, true}},
                                      4 * sizeof(uint32_t),
                                      {kMotionTile},
                                      {}}) {}

PassIO MotionTilesPass::declare() const {
    PassIO io;
    io.sampled = {kObjectVelocityImage};
    io.color.push_back({kMotionTilesImage, tile_desc(), std::nullopt});
    return io;
}

std::vector<uint8_t> MotionTilesPass::push_constants(const PassContext& ctx) const {
    struct {
        uint32_t eye_base;
        uint32_t moved;
        uint32_t render_extent[2];
    } push{ctx.eye_base, moved_ ? 1u : 0u, {ctx.render.width, ctx.render.height}};  // mirrors shaders/motion_tiles.frag
    return push_bytes(push);
}

MotionNeighboursPass::MotionNeighboursPass(vk::VulkanContext& ctx, const FrameResources& frame)
    : FullscreenPass(ctx, frame, motion_neighbours_frag_spv,
                     FullscreenConfig{{FullscreenInput{kMotionTilesImage, VK_NULL_HANDLE, true}},
                                      6 * sizeof(uint32_t),
                                      {},
                                      {}}) {}

PassIO MotionNeighboursPass::declare() const {
    PassIO io;
    io.sampled = {kMotionTilesImage};
    io.color.push_back({kMotionNeighboursImage, tile_desc(), std::nullopt});
    return io;
}

std::vector<uint8_t> MotionNeighboursPass::push_constants(const PassContext& ctx) const {
    const VkExtent2D tiles = fraction_of(ctx.render, kMotionTile);
    struct {
        uint32_t eye_base;
        uint32_t pad;
        uint32_t render_extent[2];
        uint32_t tiles[2];
    } push{ctx.eye_base, 0, {ctx.render.width, ctx.render.height}, {tiles.width, tiles.height}};
    return push_bytes(push);  // mirrors `Params` in shaders/motion_neighbours.frag
}

}  // namespace parallax
