#pragma once
// Motion blur's velocity dilation (docs/rendering.md, "Depth of field and motion blur"; the
// tile and neighbour maxima of McGuire et al. 2012, "A reconstruction filter for plausible
// motion blur"): a still pixel that a moving instance's trail passes over has no motion of
// its own, so it learns the nearby movers' from two tiny passes at 1/kMotionTile size.
//   motion_tiles       object_velocity -> motion_tiles (the fastest mover per tile)
//   motion_neighbours  motion_tiles -> motion_neighbours (the fastest of the 3 × 3 tiles)
// motion_blur then gathers along that motion where the pixel itself is still, and takes a
// sample's colour only where a mover is visible there whose own trail reaches the pixel.
// One tile of 16 render pixels: a trail reaches at least 16 px over the still world.
#include "render/passes/fullscreen_pass.hpp"

namespace parallax {

constexpr uint32_t kMotionTile = 16;
constexpr const char* kMotionTilesImage = "motion_tiles";
constexpr const char* kMotionNeighboursImage = "motion_neighbours";
// Both images: rg the mover's motion over the frame in uv, b its screen depth, a = 1 if any.
constexpr VkFormat kMotionTileFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

class MotionTilesPass final : public FullscreenPass {
public:
    MotionTilesPass(vk::VulkanContext& ctx, const FrameResources& frame);

    std::string name() const override { return "motion_tiles"; }
    PassIO declare() const override;
    // Whether any instance moved since the previous frame: else every tile is still, unread.
    void set_moved(bool moved) { moved_ = moved; }

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
    bool moved_ = false;
};

class MotionNeighboursPass final : public FullscreenPass {
public:
    MotionNeighboursPass(vk::VulkanContext& ctx, const FrameResources& frame);

    std::string name() const override { return "motion_neighbours"; }
    PassIO declare() const override;

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override;
};

}  // namespace parallax
