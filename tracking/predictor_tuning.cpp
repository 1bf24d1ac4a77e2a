#include "tracking/predictor_tuning.hpp"

#include <algorithm>
#include <cmath>

#include "tracking/prediction_evaluator.hpp"
#include "tracking/predictor_registry.hpp"

namespace parallax {
namespace {

const std::vector<double> kHorizons = {10, 20, 30, 50};  // ascending, as collect_errors keeps them

struct Percentiles {
    ErrorStats at[4];  // per kHorizons entry
};

Percentiles angular_stats(const Trace& trace, PosePredictor& predictor) {
    std::vector<HorizonErrors> e = collect_errors(trace, predictor, kHorizons);
    Percentiles p;
    for (size_t k = 0; k < kHorizons.size(); ++k) p.at[k] = summarize_errors(std::move(e[k].angular_deg));
    return p;
}

double ratio(double v, double ref) { return ref > 0.0 ? v / ref : (v > 0.0 ? 1e3 : 1.0); }

}  // namespace

PredictorScorer::PredictorScorer(std::vector<const Trace*> traces) : traces_(std::move(traces)) {
    for (const Trace* t : traces_) {
        auto h = make_predictor("hold");
        const Percentiles p = angular_stats(*t, *h);
        HoldRef r{p.at[2].p50, p.at[2].p99, p.at[3].p99, {}};
        for (int k = 0; k < 2; ++k) {
            r.short_p[k][0] = p.at[k].p50;
            r.short_p[k][1] = p.at[k].p95;
            r.short_p[k][2] = p.at[k].p99;
        }
        hold_.push_back(r);
    }
}

ModelScore PredictorScorer::score(const std::string& model_name, PosePredictor& predictor) const {
    ModelScore out;
    out.model = model_name;
    for (size_t i = 0; i < traces_.size(); ++i) {
        const Percentiles p = angular_stats(*traces_[i], predictor);
        const HoldRef& h = hold_[i];
        TraceScore s;
        s.p50_30 = ratio(p.at[2].p50, h.p50_30);
        s.p99_30 = ratio(p.at[2].p99, h.p99_30);
        s.p99_50 = ratio(p.at[3].p99, h.p99_50);
        for (int k = 0; k < 2; ++k) {
            const double mine[3] = {p.at[k].p50, p.at[k].p95, p.at[k].p99};
            for (int q = 0; q < 3; ++q) s.short_penalty += std::max(0.0, ratio(mine[q], h.short_p[k][q]) - 1.0);
        }
        s.score = (s.p50_30 + s.p99_30 + s.p99_50) / 3.0 + 10.0 * s.short_penalty;
        if (!std::isfinite(s.score)) s.score = 1e9;  // a diverging candidate loses, it does not stop the search
        out.per_trace.push_back(s);
        out.mean += s.score / static_cast<double>(traces_.size());
    }
    return out;
}

TuningResult tune_model(const std::string& model, const PredictorScorer& scorer, const TuningOptions& options) {
    TuningResult r;
    r.model = model;
    r.params = model_params(model);
    auto evaluate = [&](const ParamList& params) {
        ++r.evaluations;
        auto predictor = make_predictor_with(model, params);
        return scorer.score(model, *predictor);
    };
    r.best = evaluate(r.params);
    r.start_measure = r.best.mean;
    double log_ratio = std::log(options.ratio);
    double linear_fraction = 0.25;  // of the range
    int halvings = 0;
    for (int round = 0; round < options.max_rounds; ++round) {
        bool improved = false;
        for (size_t i = 0; i < r.params.size(); ++i) {
            const TunableParam base = r.params[i];
            for (int dir : {-1, +1}) {
                ParamList trial = r.params;
                TunableParam& p = trial[i];
                p.value = base.log_scale ? base.value * std::exp(dir * log_ratio)
                                         : base.value + dir * linear_fraction * (base.hi - base.lo);
                p.value = std::clamp(p.value, p.lo, p.hi);
                if (p.value == r.params[i].value) continue;
                const ModelScore s = evaluate(trial);
                if (s.mean < r.best.mean) {
                    r.best = s;
                    r.params = trial;
                    r.accepted.push_back({p.name, p.value, s.mean});
                    improved = true;
                }
            }
        }
        if (!improved) {
            if (++halvings > options.min_halvings) break;
            log_ratio *= 0.5;
            linear_fraction *= 0.5;
        }
    }
    return r;
}

}  // namespace parallax
