#include "runtime/frame/mann_whitney.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/frame/replay_report.hpp"

namespace parallax {
namespace {

std::vector<double> finite_only(std::vector<double> v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return std::isnan(x); }), v.end());
    return v;
}

}  // namespace

MannWhitney mann_whitney_u(std::vector<double> a, std::vector<double> b) {
    a = finite_only(std::move(a));
    b = finite_only(std::move(b));
    MannWhitney result;
    const double na = double(a.size()), nb = double(b.size());
    if (a.empty() || b.empty()) return result;
    // Pool (value, from a?) and rank with mid-ranks for ties.
    std::vector<std::pair<double, bool>> pooled;
    for (double x : a) pooled.push_back({x, true});
    for (double x : b) pooled.push_back({x, false});
    std::sort(pooled.begin(), pooled.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
    double rank_sum_a = 0.0, tie_term = 0.0;
    for (size_t i = 0; i < pooled.size();) {
        size_t j = i;
        while (j < pooled.size() && pooled[j].first == pooled[i].first) ++j;
        const double mid_rank = 0.5 * double(i + 1 + j);  // ranks i+1 .. j
        for (size_t k = i; k < j; ++k)
            if (pooled[k].second) rank_sum_a += mid_rank;
        const double t = double(j - i);
        tie_term += t * t * t - t;
        i = j;
    }
    const double n = na + nb;
    result.u = rank_sum_a - na * (na + 1.0) / 2.0;
    const double mean = na * nb / 2.0;
    const double variance = na * nb / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
    if (!(variance > 0.0)) return result;  // every value the same: no evidence either way
    result.z = std::max(0.0, std::abs(result.u - mean) - 0.5) / std::sqrt(variance);
    result.p = std::erfc(result.z / std::sqrt(2.0));
    return result;
}

const char* to_string(Change change) {
    switch (change) {
        case Change::Same: return "same";
        case Change::Improved: return "improved";
        case Change::Regressed: return "regressed";
        case Change::TooFewSamples: return "too few samples";
    }
    return "?";
}

SampleComparison compare_samples(const std::vector<double>& baseline, const std::vector<double>& current,
                                 const ComparisonRule& rule) {
    SampleComparison c;
    const std::vector<double> a = finite_only(baseline), b = finite_only(current);
    if (a.size() < rule.min_samples || b.size() < rule.min_samples) {
        c.change = Change::TooFewSamples;
        return c;
    }
    c.baseline_median = percentiles(a).p50;
    c.current_median = percentiles(b).p50;
    c.effect = c.baseline_median != 0.0 ? (c.current_median - c.baseline_median) / std::abs(c.baseline_median) : 0.0;
    c.p = mann_whitney_u(a, b).p;
    if (c.p < rule.alpha && std::abs(c.effect) >= rule.min_effect)
        c.change = c.effect > 0.0 ? Change::Regressed : Change::Improved;
    return c;
}

}  // namespace parallax
