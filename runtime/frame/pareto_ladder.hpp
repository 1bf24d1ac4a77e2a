#pragma once
// The governor's ladder by the measured trade (issue 12): which quality knob to turn down
// next. Each knob has a curve — per level (0 = full quality) the frame-cost factor
// relative to level 0 and the error against a high-quality reference. From every knob at
// full quality, each step turns one knob down to the cheaper level that adds the least
// error per cost saved, until every knob is at its cheapest: a path along the lower
// convex hull of the joint (cost, error) trade, so that for the frame time a level buys no
// other step order reaches a lower error (for convex curves; docs/frame-loop.md).
#include <string>
#include <vector>

namespace parallax {

struct KnobCurve {
    std::string name;
    std::vector<double> cost;   // per level; cost[0] = 1, positive
    std::vector<double> error;  // per level; non-negative (RMSE against the reference)
};

// A level per knob, in the curves' order.
using JointLevels = std::vector<int>;

// The model of a joint setting: costs multiply (each knob scales what it touches of the
// frame, and the resolution scales everything), errors add in power (independent errors:
// the root of the summed squares).
double joint_cost(const std::vector<KnobCurve>& knobs, const JointLevels& levels);
double joint_error(const std::vector<KnobCurve>& knobs, const JointLevels& levels);

// Throws std::invalid_argument on a curve without levels, of unequal lengths, or with a
// cost that is not positive and finite or an error that is negative or not finite.
void check_curves(const std::vector<KnobCurve>& knobs);

// Starts at all zeros and ends where no step saves cost any more. A step's price is
// Δ(error²) / Δ(log cost) — both add over knobs, so the path is the minimiser of
// Σ error² + λ·Σ log cost as λ grows, every point on it Pareto-optimal for convex curves;
// the cheapest price goes first, the larger saving on a tie, and a step may skip levels (a
// level dearer per error than the one past it is passed over: the hull). Levels that save
// nothing are never taken.
std::vector<JointLevels> plan_pareto_ladder(const std::vector<KnobCurve>& knobs);

// Today's order, for comparison: the first knob through all its levels, then the next.
std::vector<JointLevels> fixed_order_ladder(const std::vector<KnobCurve>& knobs);

}  // namespace parallax
