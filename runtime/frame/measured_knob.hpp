#pragma once
// A knob with its measured curve: the same knob, turned the same way, but reporting the
// cost and error per level that `parallax tradeoff --curve` measured for this scene
// (runtime/governor_curves.hpp), so the governor plans its ladder by the measured trade
// (runtime/frame/pareto_ladder.hpp) instead of the model's factors and the fixed order.
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "runtime/frame/pareto_ladder.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

class MeasuredKnob final : public QualityKnob {
public:
    // Non-owning: `knob` must outlive this. Throws std::invalid_argument when the curve
    // does not have one cost and one error per level of the knob.
    MeasuredKnob(QualityKnob& knob, KnobCurve curve) : knob_(knob), curve_(std::move(curve)) {
        const size_t levels = size_t(knob_.level_count());
        if (curve_.cost.size() != levels || curve_.error.size() != levels)
            throw std::invalid_argument("knob " + knob_.name() + " has " + std::to_string(levels) +
                                        " levels, its curve " + std::to_string(curve_.cost.size()));
    }
    std::string name() const override { return knob_.name(); }
    int level_count() const override { return knob_.level_count(); }
    int level() const override { return knob_.level(); }
    void set_level(int level) override { knob_.set_level(level); }
    double cost_factor_per_level() const override { return knob_.cost_factor_per_level(); }
    std::vector<double> error_per_level() const override { return curve_.error; }
    std::vector<double> cost_per_level() const override { return curve_.cost; }

private:
    QualityKnob& knob_;
    KnobCurve curve_;
};

}  // namespace parallax
