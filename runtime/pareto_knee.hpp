#pragma once
// The knee of a measured speed/accuracy trade (issue 12's budgets are stated "at the Pareto
// knee"): of the settings no other setting beats on both cost and error (the front), the one
// after which more cost buys the least. The rule is Kneedle's (Satopää et al., "Finding a
// 'Kneedle' in a Haystack", 2011) on log cost and log error, each normalised to [0, 1] over
// the front: the point farthest below the straight line from the front's cheapest end to its
// most accurate end. Logarithms because both axes span decades and a knee should not move
// when a unit changes. docs/performance.md, "Speed and accuracy".
#include <cstddef>
#include <optional>
#include <vector>

namespace parallax {

struct TradePoint {
    double cost = 0.0;   // positive (ms)
    double error = 0.0;  // non-negative (RMSE)
};

// Indices of the Pareto front, cheapest first: each strictly more accurate than every
// cheaper one (a tie in cost keeps the more accurate). Points with a cost that is not
// positive and finite, or an error that is negative or not finite, are left out.
std::vector<size_t> pareto_front(const std::vector<TradePoint>& points);

// The knee's index into `points`; nullopt with fewer than three front points (a line has no
// knee). An error of 0 counts as the front's least positive error over 10 (log 0 is not a
// place on the axis).
std::optional<size_t> pareto_knee(const std::vector<TradePoint>& points);

// The front's points whose distance below that chord is at least `share` of the knee's,
// cheapest first (the knee among them); empty where there is no knee. A front with a flat
// bend has several, and measurement noise moves the knee among them: a budget judged at
// the knee should be read against all of them.
std::vector<size_t> pareto_bend(const std::vector<TradePoint>& points, double share = 0.8);

}  // namespace parallax
