#pragma once
// The test source of the HDR chain's tests (tonemap_test, bloom_test): writes `hdr_color`
// in RGBA32F from tests/render/shaders/test_hdr_source.frag, so that luminances a half
// float cannot hold (1e-9, 1e6) and NaN / ±Inf reach the chain's passes directly.
#include <cstring>

#include <glm/glm.hpp>

#include "render/passes/fullscreen_pass.hpp"
#include "shaders/test_hdr_source.frag.spv.h"

namespace parallax::testing {

struct SourcePush {
    uint32_t eye_base = 0;
    uint32_t mode = 0;  // 0 constant, 1 ramp, 2 NaN / ±Inf columns
    float log_lo = 0.0f, log_hi = 0.0f;
    float colour[4] = {0, 0, 0, 1};
};

class HdrSourcePass final : public FullscreenPass {
public:
    HdrSourcePass(vk::VulkanContext& ctx, const FrameResources& frame)
        : FullscreenPass(ctx, frame, test_hdr_source_frag_spv, FullscreenConfig{{}, sizeof(SourcePush), {}, {}}) {}
    std::string name() const override { return "hdr_source"; }
    PassIO declare() const override {
        PassIO io;
        io.color.push_back({"hdr_color", {VK_FORMAT_R32G32B32A32_SFLOAT, SizeClass::Render, 2},
                            std::array<float, 4>{0, 0, 0, 1}});
        return io;
    }
    void set(uint32_t mode, glm::vec3 colour, float log_lo = 0.0f, float log_hi = 0.0f) {
        params_ = SourcePush{0, mode, log_lo, log_hi, {colour.r, colour.g, colour.b, 1.0f}};
    }

private:
    std::vector<uint8_t> push_constants(const PassContext& ctx) const override {
        SourcePush push = params_;
        push.eye_base = ctx.eye_base;
        std::vector<uint8_t> bytes(sizeof push);
        std::memcpy(bytes.data(), &push, sizeof push);
        return bytes;
    }
    SourcePush params_;
};

}  // namespace parallax::testing
