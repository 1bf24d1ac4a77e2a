#pragma once
// A quality setting the budget governor may turn down after the render resolution has
// reached its floor: effect sample counts (ambient occlusion rays, shadow taps, ...). Each
// renderer feature that wants to be governed implements one and registers it.
#include <string>
#include <vector>

namespace parallax {

class QualityKnob {
public:
    virtual ~QualityKnob() = default;
    virtual std::string name() const = 0;
    // At least 1. Level 0 is full quality; higher levels are cheaper.
    virtual int level_count() const = 0;
    virtual int level() const = 0;
    // Called by the governor with 0 <= level < level_count(); takes effect next frame.
    virtual void set_level(int level) = 0;
    // Rough frame-cost factor of one step down (0.85: a step saves 15%), used to predict a
    // level's cost before it has been measured.
    virtual double cost_factor_per_level() const { return 0.85; }
    // Measured error of each level against full quality (level_count() values, [0] = 0
    // usually), from the tradeoff curves the project ships; empty: not measured. Only when
    // every knob and the resolution have errors does the governor order its ladder by the
    // measured trade (runtime/frame/pareto_ladder.hpp) instead of the fixed order.
    virtual std::vector<double> error_per_level() const { return {}; }
    // Measured frame-cost factor of each level relative to level 0 (level_count() values,
    // [0] = 1), from the same curves; empty: cost_factor_per_level()^level is the model.
    virtual std::vector<double> cost_per_level() const { return {}; }
};

}  // namespace parallax
