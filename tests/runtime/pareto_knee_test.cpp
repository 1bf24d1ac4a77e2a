// The knee rule of runtime/pareto_knee.hpp on made-up fronts (no device).
#include "runtime/pareto_knee.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace parallax {
namespace {

TEST(ParetoFront, KeepsOnlyPointsNothingCheaperBeats) {
    // (cost, error): index 1 is beaten by 0 (dearer and worse), 3 ties 2's cost with a larger error.
    const std::vector<TradePoint> points{{1, 0.5}, {2, 0.6}, {4, 0.2}, {4, 0.3}, {8, 0.1}, {16, 0.1}};
    EXPECT_EQ(pareto_front(points), (std::vector<size_t>{0, 2, 4}));
}

TEST(ParetoFront, LeavesOutPointsThatAreNotMeasurements) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<TradePoint> points{{0, 0.1}, {-1, 0.1}, {1, nan}, {nan, 0.1}, {2, -0.1}, {3, 0.2}};
    EXPECT_EQ(pareto_front(points), (std::vector<size_t>{5}));
}

TEST(ParetoKnee, IsWhereMoreCostStopsBuyingError) {
    // Error halves per doubling of cost up to cost 8, then barely moves: the knee is at 8,
    // whatever order the points come in.
    const std::vector<TradePoint> points{{64, 0.045}, {1, 0.8}, {8, 0.1}, {2, 0.4}, {4, 0.2}, {16, 0.08}, {32, 0.06}};
    ASSERT_TRUE(pareto_knee(points).has_value());
    EXPECT_EQ(*pareto_knee(points), 2u);
}

TEST(ParetoKnee, FollowsTheBendNotTheListOrTheUnits) {
    // The bend moved to cost 2: error falls fast to there, slowly after. Scaling either axis
    // (ms → s, RMSE → percent) moves nothing: the rule works on normalised logarithms.
    std::vector<TradePoint> points{{1, 1.0}, {2, 0.05}, {4, 0.04}, {8, 0.03}, {16, 0.02}};
    EXPECT_EQ(*pareto_knee(points), 1u);
    for (TradePoint& p : points) {
        p.cost *= 1e-3;
        p.error *= 100.0;
    }
    EXPECT_EQ(*pareto_knee(points), 1u);
}

TEST(ParetoKnee, NeedsThreeFrontPointsAndAnErrorToTrade) {
    EXPECT_FALSE(pareto_knee({}).has_value());
    EXPECT_FALSE(pareto_knee({{1, 0.5}, {2, 0.1}}).has_value());
    EXPECT_FALSE(pareto_knee({{1, 0.5}, {2, 0.6}, {3, 0.7}}).has_value());  // a front of one
    // A straight line in log-log has no point below its chord.
    EXPECT_FALSE(pareto_knee({{1, 1.0}, {2, 0.5}, {4, 0.25}, {8, 0.125}}).has_value());
    // An exact setting on the front (error 0) is still a place on the axis.
    EXPECT_EQ(*pareto_knee({{1, 1.0}, {2, 0.01}, {4, 0.005}, {8, 0.0}}), 1u);
}

TEST(ParetoBend, ListsTheSettingsAsFarBelowTheChordAsTheKnee) {
    // Cost 4 and 5 sit at the same distance below the chord (0.436 of the normalised axes):
    // either could be the knee; the bend names both, cheapest first, and nothing else.
    const std::vector<TradePoint> flat{{64, 0.05}, {5, 0.085}, {1, 1.0}, {4, 0.1}};
    const std::vector<size_t> bend = pareto_bend(flat);
    EXPECT_EQ(bend, (std::vector<size_t>{3, 1}));
    ASSERT_TRUE(pareto_knee(flat).has_value());
    EXPECT_NE(std::find(bend.begin(), bend.end(), *pareto_knee(flat)), bend.end());
    // A sharp bend: the knee alone (cost 16 is 0.60 and cost 4 0.67 of its distance).
    const std::vector<TradePoint> sharp{{64, 0.045}, {1, 0.8}, {8, 0.1}, {2, 0.4}, {4, 0.2}, {16, 0.08}, {32, 0.06}};
    EXPECT_EQ(pareto_bend(sharp), (std::vector<size_t>{2}));
    EXPECT_TRUE(pareto_bend({{1, 0.5}, {2, 0.1}}).empty());
}

}  // namespace
}  // namespace parallax
