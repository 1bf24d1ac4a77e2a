#include "runtime/pareto_knee.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax {

std::vector<size_t> pareto_front(const std::vector<TradePoint>& points) {
    std::vector<size_t> order;
    for (size_t i = 0; i < points.size(); ++i) {
        const TradePoint& p = points[i];
        if (std::isfinite(p.cost) && p.cost > 0.0 && std::isfinite(p.error) && p.error >= 0.0) order.push_back(i);
    }
    std::sort(order.begin(), order.end(), [&](size_t a, size_t b) {
        if (points[a].cost != points[b].cost) return points[a].cost < points[b].cost;
        return points[a].error < points[b].error;
    });
    std::vector<size_t> front;
    double best = std::numeric_limits<double>::infinity();
    for (size_t i : order)
        if (points[i].error < best) {
            front.push_back(i);
            best = points[i].error;
        }
    return front;
}

namespace {

struct BelowChord {
    size_t index;
    double below;  // the normalised distance below the chord, ∝ 1 − x − y
};

// Every front point's distance below the chord from the cheapest end to the most accurate
// one, cheapest first; empty with fewer than three front points or no error to trade.
std::vector<BelowChord> below_chord(const std::vector<TradePoint>& points) {
    const std::vector<size_t> front = pareto_front(points);
    if (front.size() < 3) return {};
    double least_positive = std::numeric_limits<double>::infinity();
    for (size_t i : front)
        if (points[i].error > 0.0) least_positive = std::min(least_positive, points[i].error);
    if (!std::isfinite(least_positive)) return {};  // every error 0: nothing to trade
    auto log_error = [&](size_t i) { return std::log(std::max(points[i].error, least_positive / 10.0)); };
    const double x0 = std::log(points[front.front()].cost), x1 = std::log(points[front.back()].cost);
    const double y0 = log_error(front.front()), y1 = log_error(front.back());
    // Along the front cost rises and error falls: x from 0 (cheapest) to 1, y from 1 (its
    // error) to 0. The chord is x + y = 1; a point's distance below it is ∝ 1 − x − y.
    std::vector<BelowChord> out;
    for (size_t i : front) {
        const double x = (std::log(points[i].cost) - x0) / (x1 - x0);
        const double y = (log_error(i) - y1) / (y0 - y1);
        out.push_back({i, 1.0 - x - y});
    }
    return out;
}

// The knee among the distances: the farthest below the chord; none where no point is (a
// straight front, within rounding).
std::optional<BelowChord> farthest_below(const std::vector<BelowChord>& distances) {
    std::optional<BelowChord> knee;
    for (const BelowChord& p : distances)
        if (p.below > (knee ? knee->below : 1e-9)) knee = p;
    return knee;
}

}  // namespace

std::optional<size_t> pareto_knee(const std::vector<TradePoint>& points) {
    const std::optional<BelowChord> knee = farthest_below(below_chord(points));
    return knee ? std::optional<size_t>(knee->index) : std::nullopt;
}

std::vector<size_t> pareto_bend(const std::vector<TradePoint>& points, double share) {
    const std::vector<BelowChord> distances = below_chord(points);
    const std::optional<BelowChord> knee = farthest_below(distances);
    std::vector<size_t> bend;
    if (!knee) return bend;
    for (const BelowChord& p : distances)
        if (p.below >= share * knee->below) bend.push_back(p.index);
    return bend;
}

}  // namespace parallax
