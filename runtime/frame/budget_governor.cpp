#include "runtime/frame/budget_governor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <stdexcept>
#include <utility>

namespace parallax {
namespace {

std::string format_ms(const char* format, double a_ns, double b_ns, double share) {
    char text[160];
    std::snprintf(text, sizeof text, format, a_ns * 1e-6, share * 100.0, b_ns * 1e-6);
    return text;
}

}  // namespace

std::vector<double> default_resolution_scales() {
    std::vector<double> scales;
    for (int k = 0; k <= 8; ++k) scales.push_back(std::exp2(-k / 4.0));
    scales.back() = 0.25;  // exact floor, not 0.2500000001
    return scales;
}

BudgetGovernor::BudgetGovernor(const BudgetGovernorConfig& config) : config_(config) {
    const auto& scales = config_.resolution_scales;
    if (scales.empty()) throw std::invalid_argument("governor: no resolution scales");
    for (size_t i = 0; i < scales.size(); ++i) {
        if (!(scales[i] > 0.0) || (i > 0 && !(scales[i] < scales[i - 1]))) {
            throw std::invalid_argument("governor: resolution scales must be positive and decreasing");
        }
    }
    if (!config_.resolution_error.empty() && config_.resolution_error.size() != scales.size())
        throw std::invalid_argument("governor: resolution_error needs one value per resolution scale");
    if (!config_.resolution_cost.empty() && config_.resolution_cost.size() != scales.size())
        throw std::invalid_argument("governor: resolution_cost needs one value per resolution scale");
    plan();
    level_ = std::clamp(config_.initial_level, 0, level_count() - 1);
    changes_.push_back({0, level_, resolution_scale(), "initial level", {}});
}

void BudgetGovernor::add_knob(QualityKnob& knob) {
    knobs_.push_back(&knob);
    knob.set_level(0);
    plan();
    // The initial entry lists the knobs too, so a report shows what the governor may turn.
    if (changes_.size() == 1) changes_.front().knobs.emplace_back(knob.name(), knob.level());
}

void BudgetGovernor::plan() {
    // Without measured costs, cost is taken as proportional to the pixel count: it
    // overstates what a step up costs when part of the frame is fixed, which errs on the
    // side of not raising.
    KnobCurve resolution{"resolution", config_.resolution_cost, config_.resolution_error};
    if (resolution.cost.empty())
        for (double s : config_.resolution_scales) resolution.cost.push_back(s * s);
    by_trade_ = config_.plan_by_trade && !resolution.error.empty();
    if (resolution.error.empty()) resolution.error.assign(resolution.cost.size(), 0.0);
    curves_ = {resolution};
    for (const QualityKnob* knob : knobs_) {
        KnobCurve curve{knob->name(), knob->cost_per_level(), knob->error_per_level()};
        const int levels = std::max(1, knob->level_count());
        if (curve.cost.size() != size_t(levels)) {
            curve.cost.clear();
            for (int l = 0; l < levels; ++l) curve.cost.push_back(std::pow(knob->cost_factor_per_level(), l));
        }
        by_trade_ = by_trade_ && curve.error.size() == curve.cost.size();
        if (curve.error.size() != curve.cost.size()) curve.error.assign(curve.cost.size(), 0.0);
        curves_.push_back(curve);
    }
    ladder_ = by_trade_ ? plan_pareto_ladder(curves_) : fixed_order_ladder(curves_);
    memory_.assign(ladder_.size(), LevelMemory{});
    step_ratio_.assign(ladder_.size() - 1, std::nullopt);
    level_ = std::min(level_, level_count() - 1);
}

int BudgetGovernor::level_count() const { return static_cast<int>(ladder_.size()); }

double BudgetGovernor::resolution_scale() const {
    return config_.resolution_scales[static_cast<size_t>(ladder_[static_cast<size_t>(level_)][0])];
}

double BudgetGovernor::model_cost_factor(int level) const {
    return joint_cost(curves_, ladder_[static_cast<size_t>(level)]);
}

std::optional<double> BudgetGovernor::measured_step_ratio(int step) const {
    if (step < 0 || step >= static_cast<int>(step_ratio_.size())) return std::nullopt;
    return step_ratio_[static_cast<size_t>(step)];
}

double BudgetGovernor::step_ratio(int step) const {
    if (const auto measured = step_ratio_[static_cast<size_t>(step)]) return *measured;
    return model_cost_factor(step + 1) / model_cost_factor(step);
}

// Once per stay, when the current level's cost has first settled: if the level before it
// was a neighbour, measured up to the change (so both costs come from the same fraction of
// a second and, as far as anyone can tell, the same load), the step between them is
// measured. Later in the stay the load may have moved, so the pair would no longer match.
void BudgetGovernor::measure_step_ratios() {
    if (step_measured_ || !came_from_) return;
    step_measured_ = true;
    const int neighbour = *came_from_;
    if (std::abs(neighbour - level_) != 1) return;
    const LevelMemory& other = memory_[static_cast<size_t>(neighbour)];
    if (!other.valid || other.at_ns < changed_at_ns_ - config_.settle_ns) return;
    const int step = std::min(level_, neighbour);
    const double lower = memory_[static_cast<size_t>(step + 1)].cost_ns;
    const double upper = memory_[static_cast<size_t>(step)].cost_ns;
    if (upper > 0.0 && lower > 0.0) step_ratio_[static_cast<size_t>(step)] = lower / upper;
}

double BudgetGovernor::predicted_cost_ns(int level, int64_t now_ns) const {
    const LevelMemory& memory = memory_[static_cast<size_t>(level)];
    if (level != level_ && memory.valid && now_ns - memory.at_ns <= config_.memory_ns) {
        return memory.cost_ns;
    }
    // From the current cost along the ladder, step by step: measured ratios where there
    // are, the model's elsewhere.
    double cost = cost_.value;
    for (int step = level_; step < level; ++step) cost *= step_ratio(step);
    for (int step = level_ - 1; step >= level; --step) cost /= step_ratio(step);
    return cost;
}

// The best level predicted to land under the target; a large overshoot (native resolution
// at 3 fps) goes down several levels in one change.
int BudgetGovernor::level_to_lower_to(double budget_ns, int64_t now_ns) const {
    for (int candidate = level_ + 1; candidate < level_count(); ++candidate)
        if (predicted_cost_ns(candidate, now_ns) <= config_.lower_target * budget_ns) return candidate;
    return level_count() - 1;
}

bool BudgetGovernor::observe_calibration(int64_t now_ns, int64_t frame_ns, int64_t budget_ns) {
    const double cost = static_cast<double>(frame_ns);
    const double budget = static_cast<double>(budget_ns);
    // The current level's cost, as observe() would have smoothed it from steady frames.
    cost_ = SmoothedValue{};
    cost_.update(cost, 0, config_.cost_tau_ns);
    memory_[static_cast<size_t>(level_)] = {cost, now_ns, true};
    if (cost <= config_.lower_above * budget || level_ + 1 >= level_count()) return false;
    apply(0, level_to_lower_to(budget, now_ns),
          format_ms("calibration frame %.2f ms > %.0f%% of budget %.2f ms", cost, budget, config_.lower_above),
          now_ns);
    return true;
}

bool BudgetGovernor::observe(int64_t frame_index, int64_t now_ns, int64_t frame_ns,
                             int64_t budget_ns) {
    if (!has_changed_) {  // the first frame counts as the start of the current level
        has_changed_ = true;
        changed_at_ns_ = now_ns;
    }
    ++frames_since_change_;
    if (frames_since_change_ <= config_.ignore_frames_after_change) return false;

    const int64_t dt = has_sample_time_ ? now_ns - last_sample_ns_ : 0;
    has_sample_time_ = true;
    last_sample_ns_ = now_ns;
    cost_.update(static_cast<double>(frame_ns), dt, config_.cost_tau_ns);
    ++samples_;
    memory_[static_cast<size_t>(level_)] = {cost_.value, now_ns, true};

    if (samples_ < config_.min_samples || now_ns - changed_at_ns_ < config_.settle_ns) {
        return false;
    }
    measure_step_ratios();

    const double budget = static_cast<double>(budget_ns);
    const double cost = cost_.value;
    if (cost > config_.lower_above * budget) {
        headroom_ = false;
        if (!over_) {
            over_ = true;
            over_since_ns_ = now_ns;
        }
        if (now_ns - over_since_ns_ < config_.lower_hold_ns) return false;
        if (level_ + 1 >= level_count()) return false;  // nothing left to give
        apply(frame_index, level_to_lower_to(budget, now_ns),
              format_ms("frame time %.2f ms > %.0f%% of budget %.2f ms", cost, budget,
                        config_.lower_above),
              now_ns);
        return true;
    }

    over_ = false;
    if (level_ == 0) return false;
    const double above = predicted_cost_ns(level_ - 1, now_ns);
    if (above > config_.raise_below * budget) {
        headroom_ = false;
        return false;
    }
    if (!headroom_) {
        headroom_ = true;
        headroom_since_ns_ = now_ns;
    }
    if (now_ns - headroom_since_ns_ < config_.raise_hold_ns) return false;
    apply(frame_index, level_ - 1,
          format_ms("headroom: level above predicted %.2f ms < %.0f%% of budget %.2f ms", above,
                    budget, config_.raise_below),
          now_ns);
    return true;
}

void BudgetGovernor::set_level(int64_t frame_index, int level, const std::string& reason) {
    apply(frame_index, std::clamp(level, 0, level_count() - 1), reason,
          has_sample_time_ ? last_sample_ns_ : 0);
}

void BudgetGovernor::apply(int64_t frame_index, int level, std::string reason, int64_t now_ns) {
    came_from_ = level_;
    step_measured_ = false;
    level_ = level;
    const JointLevels& setting = ladder_[static_cast<size_t>(level)];
    for (size_t k = 0; k < knobs_.size(); ++k) knobs_[k]->set_level(setting[k + 1]);
    changes_.push_back({frame_index, level_, resolution_scale(), std::move(reason), {}});
    for (size_t k = 0; k < knobs_.size(); ++k) changes_.back().knobs.emplace_back(knobs_[k]->name(), setting[k + 1]);

    // A fresh estimate for the new level; the old one described different work.
    cost_ = SmoothedValue{};
    frames_since_change_ = 0;
    samples_ = 0;
    changed_at_ns_ = now_ns;
    has_sample_time_ = false;
    headroom_ = false;
    over_ = false;
}

}  // namespace parallax
