#pragma once
// The governor's foveation knobs (issue 16; docs/frame-loop.md, "Foveation knobs"): the
// periphery's scale and the inset's size, registered only when the frames are foveated,
// the periphery first so that the fixed order lowers it before the centre. Their levels
// are the run's start and the points of `parallax tradeoff --knob foveation`'s grid below
// it; the cost factors and errors are that tradeoff's (docs/rendering.md, "Foveated
// rendering"): sun_shadows, vive-90 at scale 0.5, lavapipe. The errors are the
// density-weighted panel RMSE, the same space as the resolution curve's (the native panel,
// display-clamped, sRGB-decoded), given only when the run starts on the grid. The governor
// measures each step's real cost ratio as it runs (BudgetGovernor::measured_step_ratio).
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "render/stereo_renderer.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

// The tradeoff's grid and what it measured at each point (tree and command in the docs).
struct FoveationGrid {
    static constexpr std::array<float, 3> kInsets = {0.65f, 0.5f, 0.35f};     // dearest first
    static constexpr std::array<float, 3> kPeripheries = {0.7f, 0.5f, 0.35f};  // dearest first
    // [inset][periphery]: density-weighted panel RMSE (sRGB-decoded, display-clamped).
    static const std::array<std::array<double, 3>, 3>& rmse();
    // Whole-frame cost factor of one step down each axis (geometric mean over the grid).
    static double periphery_step_cost();
    static double inset_step_cost();
    // The grid's index of `value` (within 1e-4), nullopt off the grid.
    static std::optional<size_t> index(const std::array<float, 3>& axis, float value);
};

// Levels: `start` then the grid's values below it.
std::vector<float> foveation_levels(const std::array<float, 3>& grid, float start);

// The error each level adds to the start's, in the planner's model (errors independent, so
// their squares add): sqrt(max(0, E(level)² − E(start)²)); empty off the grid.
std::vector<double> foveation_level_errors(const std::vector<float>& levels, bool periphery_axis, float other);

class PeripheryScaleKnob final : public QualityKnob {
public:
    explicit PeripheryScaleKnob(StereoRenderer& renderer);
    std::string name() const override { return "periphery_scale"; }
    int level_count() const override { return int(scales_.size()); }
    int level() const override { return level_; }
    void set_level(int level) override;
    double cost_factor_per_level() const override { return FoveationGrid::periphery_step_cost(); }
    std::vector<double> error_per_level() const override { return errors_; }
    float scale(int level) const { return scales_[size_t(level)]; }

private:
    StereoRenderer& renderer_;
    std::vector<float> scales_;
    std::vector<double> errors_;
    int level_ = 0;
};

class InsetKnob final : public QualityKnob {
public:
    explicit InsetKnob(StereoRenderer& renderer);
    std::string name() const override { return "inset"; }
    int level_count() const override { return int(insets_.size()); }
    int level() const override { return level_; }
    // A new inset size recompiles the renderer's graph: a hitch frame, as the MSAA knob's.
    void set_level(int level) override;
    double cost_factor_per_level() const override { return FoveationGrid::inset_step_cost(); }
    std::vector<double> error_per_level() const override { return errors_; }
    float inset(int level) const { return insets_[size_t(level)]; }

private:
    StereoRenderer& renderer_;
    std::vector<float> insets_;
    std::vector<double> errors_;
    int level_ = 0;
};

}  // namespace parallax
