#include "runtime/foveation_knobs.hpp"

#include <algorithm>

namespace parallax {

const std::array<std::array<double, 3>, 3>& FoveationGrid::rmse() {
    // `parallax tradeoff --knob foveation` (docs/rendering.md, "Foveated rendering"): the
    // density_weighted rmse of each inset (row) × periphery (column). Not monotone in the
    // periphery: 0.35 lands closer to the reference than 0.5 on this scene (as the uniform
    // 0.42× does than 0.5×: where the resampled edges fall).
    static const std::array<std::array<double, 3>, 3> table{{
        {0.0010101, 0.0013319, 0.0012727},
        {0.0015120, 0.0024337, 0.0020352},
        {0.0019222, 0.0031759, 0.0026116},
    }};
    return table;
}

// The same tradeoff's whole-frame GPU ms (41 round-robin frames): the geometric mean over the
// grid of one step's ratio, 0.868–0.925 per periphery step, 0.885–0.917 per inset step.
double FoveationGrid::periphery_step_cost() { return 0.89; }
double FoveationGrid::inset_step_cost() { return 0.90; }

std::optional<size_t> FoveationGrid::index(const std::array<float, 3>& axis, float value) {
    for (size_t i = 0; i < axis.size(); ++i)
        if (std::abs(axis[i] - value) < 1e-4f) return i;
    return std::nullopt;
}

std::vector<float> foveation_levels(const std::array<float, 3>& grid, float start) {
    std::vector<float> levels{start};
    for (float value : grid)
        if (value < start - 1e-4f) levels.push_back(value);
    return levels;
}

std::vector<double> foveation_level_errors(const std::vector<float>& levels, bool periphery_axis, float other) {
    const auto& own_axis = periphery_axis ? FoveationGrid::kPeripheries : FoveationGrid::kInsets;
    const auto& other_axis = periphery_axis ? FoveationGrid::kInsets : FoveationGrid::kPeripheries;
    const std::optional<size_t> o = FoveationGrid::index(other_axis, other);
    std::vector<size_t> own;
    for (float level : levels) {
        const std::optional<size_t> i = FoveationGrid::index(own_axis, level);
        if (!i || !o) return {};
        own.push_back(*i);
    }
    const auto error = [&](size_t i) {
        return periphery_axis ? FoveationGrid::rmse()[*o][i] : FoveationGrid::rmse()[i][*o];
    };
    const double start = error(own.front());
    std::vector<double> errors;
    for (size_t i : own) errors.push_back(std::sqrt(std::max(0.0, error(i) * error(i) - start * start)));
    return errors;
}

PeripheryScaleKnob::PeripheryScaleKnob(StereoRenderer& renderer) : renderer_(renderer) {
    const Foveation& f = renderer.foveation().value();
    scales_ = foveation_levels(FoveationGrid::kPeripheries, f.periphery_scale);
    errors_ = foveation_level_errors(scales_, true, f.inset);
}

void PeripheryScaleKnob::set_level(int level) {
    level_ = level;
    renderer_.set_periphery_scale(scales_[size_t(level)]);
}

InsetKnob::InsetKnob(StereoRenderer& renderer) : renderer_(renderer) {
    const Foveation& f = renderer.foveation().value();
    insets_ = foveation_levels(FoveationGrid::kInsets, f.inset);
    errors_ = foveation_level_errors(insets_, false, f.periphery_scale);
}

void InsetKnob::set_level(int level) {
    level_ = level;
    renderer_.set_inset(insets_[size_t(level)]);
}

}  // namespace parallax
