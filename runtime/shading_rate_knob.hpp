#pragma once
// The governor's knob after the resolution floor: shade far instances per vertex
// (Gouraud) instead of per pixel (algorithms digest 2.1: the cheap option for small and
// far objects). Each level pulls the distance beyond which whole instances go per vertex
// closer; level 0 leaves every material as it asks.
#include <array>
#include <limits>
#include <string>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class ShadingRateKnob final : public QualityKnob {
public:
    // Metres per level: the far end of a room-scale scene first, then mid-range.
    static constexpr std::array<float, 4> kPerVertexBeyond = {std::numeric_limits<float>::infinity(), 16.0f, 6.0f,
                                                              2.0f};

    explicit ShadingRateKnob(StereoRenderer& renderer) : renderer_(renderer) {}
    std::string name() const override { return "shading_rate"; }
    int level_count() const override { return int(kPerVertexBeyond.size()); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        renderer_.set_per_vertex_beyond(kPerVertexBeyond[size_t(level)]);
    }
    // Measured on the default scene (docs/performance.md): a step saves a few percent of the
    // frame at the resolution floor.
    double cost_factor_per_level() const override { return 0.95; }

private:
    StereoRenderer& renderer_;
    int level_ = 0;
};

}  // namespace parallax
