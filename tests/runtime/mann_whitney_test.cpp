// The U statistic and its p against values worked out by hand, and the comparison's
// behaviour on samples with known shifts (seeded, so the rates below are exact every run).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "runtime/frame/mann_whitney.hpp"

namespace parallax {
namespace {

// The tortoise and the hare (Wikipedia, "Mann–Whitney U test", illustration of the
// calculation): six tortoises T and six hares H finish in the order T H H H H H T T T T T H.
// As finishing places, T = {1, 7, 8, 9, 10, 11}, H = {2, 3, 4, 5, 6, 12}.
// By hand: the rank sum of T is 46, so U_T = 46 - 6·7/2 = 25 (pairs where T's place is the
// larger one; U_H = 36 - 25 = 11, the "U = 11" of the article). Mean n_a n_b / 2 = 18,
// variance 6·6·13/12 = 39 (no ties), z = (|25 - 18| - 0.5) / √39 = 1.04083,
// two-sided p = erfc(z / √2) = 0.29795.
TEST(MannWhitney, TortoiseAndHareByHand) {
    const MannWhitney r = mann_whitney_u({1, 7, 8, 9, 10, 11}, {2, 3, 4, 5, 6, 12});
    EXPECT_DOUBLE_EQ(r.u, 25.0);
    EXPECT_NEAR(r.z, 6.5 / std::sqrt(39.0), 1e-12);
    EXPECT_NEAR(r.p, 0.29795, 1e-5);
    // Swapping the samples gives the other U and the same p.
    const MannWhitney swapped = mann_whitney_u({2, 3, 4, 5, 6, 12}, {1, 7, 8, 9, 10, 11});
    EXPECT_DOUBLE_EQ(swapped.u, 11.0);
    EXPECT_NEAR(swapped.p, r.p, 1e-12);
}

// Ties, by hand: a = {1, 2, 2}, b = {2, 3}. Pooled 1 2 2 2 3 take ranks 1, 3, 3, 3, 5 (the
// three 2s share the mid-rank of places 2-4). R_a = 1 + 3 + 3 = 7, U_a = 7 - 3·4/2 = 1
// (pair count: each of a's two 2s ties b's 2 for ½, nothing else wins: 1). Tie term
// Σ(t³ - t) = 27 - 3 = 24; variance = 3·2/12 · (6 - 24/(5·4)) = 0.5 · 4.8 = 2.4; mean 3;
// z = (|1 - 3| - 0.5)/√2.4 = 0.96825; p = erfc(z/√2) = 0.33292.
TEST(MannWhitney, TiesUseMidRanksAndTheTieCorrection) {
    const MannWhitney r = mann_whitney_u({1, 2, 2}, {2, 3});
    EXPECT_DOUBLE_EQ(r.u, 1.0);
    EXPECT_NEAR(r.z, 1.5 / std::sqrt(2.4), 1e-12);
    EXPECT_NEAR(r.p, 0.33292, 1e-5);
}

TEST(MannWhitney, DegenerateSamplesGiveNoEvidence) {
    EXPECT_EQ(mann_whitney_u({}, {1, 2}).p, 1.0);
    EXPECT_EQ(mann_whitney_u({4, 4, 4}, {4, 4}).p, 1.0);  // all tied: variance 0
    EXPECT_EQ(mann_whitney_u({NAN, 1, 2}, {3, 4}).u, 0.0);  // NaN dropped: a = {1, 2} below b
}

std::vector<double> frame_times(std::mt19937& rng, size_t n, double median_ms) {
    // Skewed like real frame times: lognormal with σ 0.15 (about ±15 % around the median).
    std::lognormal_distribution<double> d(std::log(median_ms), 0.15);
    std::vector<double> v(n);
    for (double& x : v) x = d(rng);
    return v;
}

// No shift: over 1000 seeded pairs of 60 frames each, p < α as often as α says (5 % ± 2 %,
// about 3 binomial standard deviations), and the verdict is "same" at least that often:
// the minimum effect only removes significant differences, it never adds one.
TEST(MannWhitney, NoShiftIsSameAtTheStatedFalsePositiveRate) {
    std::mt19937 rng(20261216);
    const ComparisonRule rule{0.05, 0.05, 8};
    int significant = 0, not_same = 0;
    const int trials = 1000;
    for (int t = 0; t < trials; ++t) {
        const auto a = frame_times(rng, 60, 10.0), b = frame_times(rng, 60, 10.0);
        significant += mann_whitney_u(a, b).p < rule.alpha ? 1 : 0;
        not_same += compare_samples(a, b, rule).change != Change::Same ? 1 : 0;
    }
    EXPECT_GT(significant, 30);
    EXPECT_LT(significant, 70);
    EXPECT_LE(not_same, significant);
}

// A 10 % slower median with 500 frames a side is found every time, with its size (the
// difference of two sample medians has a standard deviation of about 1.25·0.15·√(2/500) =
// 1.2 %, so 5 % is 4 of them away); the same shift the other way is an improvement.
TEST(MannWhitney, TenPercentShiftWithEnoughSamplesIsRegressed) {
    std::mt19937 rng(7);
    const ComparisonRule rule{0.01, 0.05, 8};
    for (int t = 0; t < 100; ++t) {
        const auto base = frame_times(rng, 500, 10.0), slower = frame_times(rng, 500, 11.0);
        const SampleComparison c = compare_samples(base, slower, rule);
        ASSERT_EQ(c.change, Change::Regressed) << "trial " << t << " p " << c.p << " effect " << c.effect;
        EXPECT_NEAR(c.effect, 0.10, 0.05);
        EXPECT_EQ(compare_samples(slower, base, rule).change, Change::Improved);
    }
}

// Significant but below the minimum effect: "same". Few samples: said so, not guessed.
TEST(MannWhitney, MinimumEffectAndMinimumSamples) {
    std::vector<double> base, slightly;
    for (int i = 0; i < 2000; ++i) {
        base.push_back(10.0 + 0.001 * i);
        slightly.push_back(10.2 + 0.001 * i);  // +2 %, p ≈ 0 over 2000 frames
    }
    const SampleComparison c = compare_samples(base, slightly, {0.01, 0.05, 8});
    EXPECT_LT(c.p, 1e-6);
    EXPECT_EQ(c.change, Change::Same);
    EXPECT_EQ(compare_samples({1, 2, 3}, {4, 5, 6}, {0.01, 0.05, 8}).change, Change::TooFewSamples);
}

}  // namespace
}  // namespace parallax
