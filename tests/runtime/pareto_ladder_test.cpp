// The governor's ladder by the measured trade (runtime/frame/pareto_ladder.hpp) on synthetic
// cost/error tables, against a brute-force search of every joint setting: each rung is
// Pareto-optimal (no setting is both cheaper and better), and for any frame-time budget the
// ladder reaches a lower error than the fixed order. Then the governor built on it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "runtime/frame/budget_governor.hpp"
#include "runtime/frame/pareto_ladder.hpp"

namespace parallax {
namespace {

// Resolution: each step ~0.71x the pixels and a large error (the whole image softens);
// shadows: cheap steps with small errors, then one dear; shading rate: a saving with a
// tiny error. All convex in (log cost, error²).
std::vector<KnobCurve> synthetic_table() {
    return {{"resolution", {1.0, 0.71, 0.5, 0.35, 0.25}, {0.0, 0.02, 0.035, 0.05, 0.07}},
            {"shadows", {1.0, 0.9, 0.82, 0.78}, {0.0, 0.004, 0.01, 0.03}},
            {"shading_rate", {1.0, 0.93}, {0.0, 0.001}}};
}

void every_setting(const std::vector<KnobCurve>& knobs, JointLevels& levels, size_t k,
                   std::vector<JointLevels>& out) {
    if (k == knobs.size()) {
        out.push_back(levels);
        return;
    }
    for (int l = 0; l < int(knobs[k].cost.size()); ++l) {
        levels[k] = l;
        every_setting(knobs, levels, k + 1, out);
    }
}

std::vector<JointLevels> every_setting(const std::vector<KnobCurve>& knobs) {
    std::vector<JointLevels> out;
    JointLevels levels(knobs.size(), 0);
    every_setting(knobs, levels, 0, out);
    return out;
}

// The lowest error any rung of `ladder` reaches within `budget` (relative cost).
double best_error_within(const std::vector<KnobCurve>& knobs, const std::vector<JointLevels>& ladder, double budget) {
    double best = INFINITY;
    for (const JointLevels& l : ladder)
        if (joint_cost(knobs, l) <= budget + 1e-12) {
            best = std::min(best, joint_error(knobs, l));
        }
    return best;
}

TEST(ParetoLadder, EveryRungIsParetoOptimalAgainstEveryJointSetting) {
    const std::vector<KnobCurve> knobs = synthetic_table();
    const std::vector<JointLevels> ladder = plan_pareto_ladder(knobs);
    ASSERT_GE(ladder.size(), 2u);
    EXPECT_EQ(ladder.front(), JointLevels(3, 0));
    EXPECT_EQ(ladder.back(), (JointLevels{4, 3, 1}));  // every knob at its cheapest in the end
    const std::vector<JointLevels> all = every_setting(knobs);
    for (size_t i = 0; i < ladder.size(); ++i) {
        const double cost = joint_cost(knobs, ladder[i]), error = joint_error(knobs, ladder[i]);
        if (i > 0) {
            EXPECT_LT(cost, joint_cost(knobs, ladder[i - 1]));  // every step saves
        }
        for (const JointLevels& other : all) {
            const bool dominates = joint_cost(knobs, other) <= cost + 1e-12 && joint_error(knobs, other) < error - 1e-12;
            EXPECT_FALSE(dominates) << "rung " << i << " is dominated by (" << other[0] << "," << other[1] << ","
                                    << other[2] << ")";
        }
    }
    // The cheap, nearly free steps come before the first resolution step.
    EXPECT_EQ(ladder[1], (JointLevels{0, 0, 1}));
    EXPECT_EQ(ladder[2], (JointLevels{0, 1, 1}));
}

// Over the budgets (relative frame cost 0.15 … 1) a rung of both ladders fits, the
// measured-trade ladder's best rung has the lower error at most budgets and on average: the
// fixed order spends resolution (large errors) before the cheap knobs. Not at every budget:
// one path cannot hold every Pareto-optimal setting (between two rungs another combination
// may fit better — the knapsack's integrality gap; measured here: better at 59 of 82
// budgets, by up to 0.019 RMSE, worse at 21, by at most 0.0024; mean 0.0289 vs 0.0390).
TEST(ParetoLadder, ReachesALowerErrorThanTheFixedOrderForTheSameBudget) {
    const std::vector<KnobCurve> knobs = synthetic_table();
    const std::vector<JointLevels> pareto = plan_pareto_ladder(knobs), fixed = fixed_order_ladder(knobs);
    EXPECT_EQ(fixed[1], (JointLevels{1, 0, 0}));  // resolution first
    int better = 0, worse = 0, budgets = 0;
    double pareto_sum = 0.0, fixed_sum = 0.0, worst_loss = 0.0, best_gain = 0.0;
    for (int b = 15; b <= 100; ++b) {
        const double budget = b / 100.0;
        const double p = best_error_within(knobs, pareto, budget), f = best_error_within(knobs, fixed, budget);
        if (std::isinf(f) || std::isinf(p)) continue;
        ++budgets;
        pareto_sum += p;
        fixed_sum += f;
        better += p < f - 1e-9;
        worse += p > f + 1e-9;
        worst_loss = std::max(worst_loss, p - f);
        best_gain = std::max(best_gain, f - p);
    }
    std::printf("budgets %d: better %d, worse %d, worst loss %.4f, best gain %.4f, mean %.4f vs %.4f\n", budgets,
                better, worse, worst_loss, best_gain, pareto_sum / budgets, fixed_sum / budgets);
    EXPECT_LT(pareto_sum, 0.8 * fixed_sum);
    EXPECT_GT(better, 2 * worse);
    EXPECT_LT(worst_loss, 0.25 * best_gain);
}

// A level dearer per error than the one past it is skipped (the hull); a level that saves
// nothing is never taken; bad curves are refused.
TEST(ParetoLadder, SkipsLevelsOffTheHullAndNeverTakesALevelThatSavesNothing) {
    // Level 1 saves little for much error; level 2 saves much for a little more.
    const std::vector<KnobCurve> knobs = {{"a", {1.0, 0.98, 0.5}, {0.0, 0.05, 0.06}}, {"b", {1.0, 1.0}, {0.0, 0.0}}};
    const std::vector<JointLevels> ladder = plan_pareto_ladder(knobs);
    ASSERT_EQ(ladder.size(), 2u);
    EXPECT_EQ(ladder[1], (JointLevels{2, 0}));
    EXPECT_THROW(plan_pareto_ladder({{"x", {1.0, 0.0}, {0.0, 0.1}}}), std::invalid_argument);
    EXPECT_THROW(plan_pareto_ladder({{"x", {1.0, 0.5}, {0.0, NAN}}}), std::invalid_argument);
    EXPECT_THROW(plan_pareto_ladder({{"x", {1.0, 0.5}, {0.0}}}), std::invalid_argument);
}

class TableKnob final : public QualityKnob {
public:
    TableKnob(std::string name, int levels, double factor, std::vector<double> error)
        : name_(std::move(name)), levels_(levels), factor_(factor), error_(std::move(error)) {}
    std::string name() const override { return name_; }
    int level_count() const override { return levels_; }
    int level() const override { return level_; }
    void set_level(int level) override { level_ = level; }
    double cost_factor_per_level() const override { return factor_; }
    std::vector<double> error_per_level() const override { return error_; }

private:
    std::string name_;
    int levels_;
    double factor_;
    std::vector<double> error_;
    int level_ = 0;
};

// With the resolution's and the knob's errors the governor's first step down is the cheap
// knob, at full resolution; without the resolution's errors it is today's fixed order.
TEST(ParetoLadder, TheGovernorStepsByTheMeasuredTradeWhenEveryKnobHasErrors) {
    BudgetGovernorConfig config;
    config.resolution_scales = {1.0, 0.71, 0.5};
    config.resolution_error = {0.0, 0.02, 0.04};
    BudgetGovernor governor(config);
    TableKnob knob("shading_rate", 3, 0.9, {0.0, 0.001, 0.002});
    governor.add_knob(knob);
    EXPECT_TRUE(governor.ordered_by_measured_trade());
    ASSERT_EQ(governor.level_count(), 5);
    governor.set_level(0, 1, "test");
    EXPECT_EQ(governor.resolution_scale(), 1.0);
    EXPECT_EQ(knob.level(), 1);
    governor.set_level(0, 3, "test");
    EXPECT_EQ(knob.level(), 2);
    EXPECT_EQ(governor.resolution_scale(), 0.71);

    BudgetGovernorConfig unmeasured = config;
    unmeasured.resolution_error.clear();
    BudgetGovernor fixed(unmeasured);
    TableKnob other("shading_rate", 3, 0.9, {0.0, 0.001, 0.002});
    fixed.add_knob(other);
    EXPECT_FALSE(fixed.ordered_by_measured_trade());
    fixed.set_level(0, 1, "test");
    EXPECT_EQ(fixed.resolution_scale(), 0.71);
    EXPECT_EQ(other.level(), 0);

    config.resolution_error = {0.0, 0.02};
    EXPECT_THROW(BudgetGovernor{config}, std::invalid_argument);
}

}  // namespace
}  // namespace parallax
