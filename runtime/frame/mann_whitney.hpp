#pragma once
// Comparing two runs' per-frame samples (`parallax budget --baseline`): the Mann–Whitney U
// test, as Google Benchmark's compare tool uses it (scipy's mannwhitneyu, two-sided,
// normal approximation with tie and continuity corrections), plus a minimum effect size so
// that a tiny but significant shift (thousands of frames make anything significant) is
// not called a regression. Rank-based: a few outlier frames (a preempted thread) move it
// little, unlike a t-test on means.
#include <string>
#include <vector>

namespace parallax {

struct MannWhitney {
    // U of the first sample: pairs (a, b) with a > b, plus half the ties. U_a + U_b = n_a n_b.
    double u = 0.0;
    double z = 0.0;        // standardized |U - n_a n_b / 2|, continuity-corrected (>= 0)
    double p = 1.0;        // two-sided; 1 when either sample is empty or all values tie
};

// NaN values are dropped first.
MannWhitney mann_whitney_u(std::vector<double> a, std::vector<double> b);

enum class Change { Same, Improved, Regressed, TooFewSamples };
const char* to_string(Change change);

struct SampleComparison {
    Change change = Change::Same;
    double p = 1.0;
    // (median(current) - median(baseline)) / median(baseline): +0.10 is 10% larger.
    double effect = 0.0;
    double baseline_median = 0.0;
    double current_median = 0.0;
};

struct ComparisonRule {
    double alpha = 0.01;        // p below this is a significant difference
    double min_effect = 0.05;   // and the medians must differ by this fraction, or more
    size_t min_samples = 8;     // per side; fewer: TooFewSamples (asymptotic p is unreliable)
};

// For metrics where larger is worse (times): current larger → Regressed.
SampleComparison compare_samples(const std::vector<double>& baseline, const std::vector<double>& current,
                                 const ComparisonRule& rule);

}  // namespace parallax
