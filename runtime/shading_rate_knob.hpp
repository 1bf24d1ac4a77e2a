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
    // Metres per level: beyond arm's reach first, then everything. Farther thresholds
    // (6, 16 m) were measured and dropped: they save nothing measurable on the default
    // scene, because little of a room-scale frame lies that far (docs/performance.md,
    // "Shading rate").
    static constexpr std::array<float, 3> kPerVertexBeyond = {std::numeric_limits<float>::infinity(), 2.0f, 0.0f};

    explicit ShadingRateKnob(StereoRenderer& renderer) : renderer_(renderer) {}
    std::string name() const override { return "shading_rate"; }
    int level_count() const override { return int(kPerVertexBeyond.size()); }
    int level() const override { return level_; }
    void set_level(int level) override {
        level_ = level;
        renderer_.set_per_vertex_beyond(kPerVertexBeyond[size_t(level)]);
    }
    // Measured on the default scene (docs/performance.md): both steps together take the
    // frame to 0.92-0.95x at scales 0.25-1; about 0.97 per step.
    double cost_factor_per_level() const override { return 0.97; }

private:
    StereoRenderer& renderer_;
    int level_ = 0;
};

}  // namespace parallax
