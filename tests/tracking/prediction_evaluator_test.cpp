#include <gtest/gtest.h>

#include <fstream>
#include <map>

#include "tracking/prediction_evaluator.hpp"
#include "tracking/prediction_report.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_synth.hpp"

using namespace parallax;

namespace {

const std::vector<double> kHorizons = {10, 20, 30, 50};

using Table = std::map<std::pair<std::string, double>, PredictionResult>;

Table evaluate(const Trace& t) {
    Table out;
    for (auto& r : evaluate_predictors(t, {"hold", "const-velocity", default_predictor_model()}, kHorizons))
        out[{r.model, r.horizon_ms}] = r;
    return out;
}

void expect_beats(const PredictionResult& better, const PredictionResult& worse, const std::string& what) {
    EXPECT_LT(better.angular_deg.p50, worse.angular_deg.p50) << what;
    EXPECT_LT(better.angular_deg.p95, worse.angular_deg.p95) << what;
    EXPECT_LT(better.angular_deg.mean, worse.angular_deg.mean) << what;
}

void check_trace(const Trace& t, const std::string& name, bool vs_const_velocity) {
    const Table r = evaluate(t);
    const std::string def = default_predictor_model();
    for (double h : kHorizons)
        expect_beats(r.at({def, h}), r.at({"hold", h}), name + " vs hold @" + std::to_string(h) + " ms");
    if (vs_const_velocity) expect_beats(r.at({def, 50}), r.at({"const-velocity", 50}), name + " vs const-velocity @50 ms");
}

std::string shared_trace(const char* file) { return std::string(PARALLAX_SHARED_DATA) + "/traces/" + file; }

}  // namespace

TEST(PredictionEvaluator, PercentilesInterpolate) {
    const ErrorStats s = summarize_errors({4, 1, 3, 2, 5});
    EXPECT_DOUBLE_EQ(s.p50, 3.0);
    EXPECT_DOUBLE_EQ(s.p95, 4.8);
    EXPECT_DOUBLE_EQ(s.max, 5.0);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
}

TEST(PredictionEvaluator, DefaultBeatsHoldAndConstVelocityOnRealTraces) {
    for (const char* f : {"optitrack_gameplay_120hz.csv", "optitrack_gameplay_hostclock.csv"}) {
        if (!std::ifstream(shared_trace(f))) GTEST_SKIP() << "skipped: ../shared/data not found";
        check_trace(read_trace_file(shared_trace(f)), f, /*vs_const_velocity=*/true);
    }
}

TEST(PredictionEvaluator, DefaultBeatsHoldOnNoisyJitterySynthetic) {
    for (const char* kind : {"look-around", "fast-turns", "walking"}) {
        SynthOptions o;
        o.kind = kind;
        o.seconds = 30;
        o.noise_deg = 0.1;
        o.noise_mm = 0.5;
        o.jitter_ms = 3;
        check_trace(synthesize_trace(o), std::string(kind) + " noisy", /*vs_const_velocity=*/false);
    }
}

// A still head with sensor noise has nothing to predict: the default must not extrapolate
// the noise (it ties hold; before positive-part shrinkage it was 25% worse at 50 ms).
TEST(PredictionEvaluator, DefaultIsNoWorseThanHoldOnAStillNoisyHead) {
    SynthOptions o;
    o.kind = "sitting";
    o.seconds = 30;
    o.noise_deg = 0.05;
    o.noise_mm = 0.5;
    o.jitter_ms = 3;
    const Table r = evaluate(synthesize_trace(o));
    for (double h : kHorizons) {
        const auto& def = r.at({default_predictor_model(), h});
        const auto& hold = r.at({"hold", h});
        EXPECT_LE(def.angular_deg.p50, 1.02 * hold.angular_deg.p50) << "@" << h << " ms";
        EXPECT_LE(def.angular_deg.p95, 1.02 * hold.angular_deg.p95) << "@" << h << " ms";
        EXPECT_LE(def.position_mm.p50, 1.02 * hold.position_mm.p50) << "@" << h << " ms";
    }
}

TEST(PredictionEvaluator, ReportHasTheIssueShape) {
    SynthOptions o;
    o.seconds = 2;
    const Trace t = synthesize_trace(o);
    const auto j = prediction_report_json("x.csv", t.samples.size(), evaluate_predictors(t, {"hold"}, {10}));
    EXPECT_EQ(j["trace"], "x.csv");
    EXPECT_EQ(j["samples"], 241);
    EXPECT_EQ(j["default_model"], default_predictor_model());
    EXPECT_EQ(j["results"][0]["model"], "hold");
    EXPECT_EQ(j["results"][0]["horizon_ms"], 10.0);
    for (const char* k : {"p50", "p95", "p99", "max"}) {
        EXPECT_TRUE(j["results"][0]["angular_deg"].contains(k));
        EXPECT_TRUE(j["results"][0]["position_mm"].contains(k));
    }
}
