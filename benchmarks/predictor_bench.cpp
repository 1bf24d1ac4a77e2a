// Cost of one predictor step as the renderer pays it: observe() one sample, then
// predict() the display time 30 ms ahead. Samples are a real headset log when
// ../shared/data is present, else the synthetic look-around trace at 72 Hz (the JSON's
// "input" context says which). Run:
//   build/release/benchmarks/parallax_predictor_bench --benchmark_out=FILE.json --benchmark_out_format=json
// Compare models as ratios within one run (the machine is shared); docs/tracking.md has
// the figures.
#include <benchmark/benchmark.h>

#include <filesystem>

#include "tracking/predictor_registry.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_synth.hpp"

namespace {

using namespace parallax;

const std::string kHeadsetLog = std::string(PARALLAX_SHARED_DATA) + "/traces/headset_quest2_traj2.csv";

const Trace& input_trace() {
    static const Trace trace = [] {
        if (std::filesystem::exists(kHeadsetLog)) return read_trace_file(kHeadsetLog);
        SynthOptions o;
        o.kind = "look-around";
        o.seconds = 60;
        o.rate_hz = 72;
        o.noise_deg = 0.1;
        return synthesize_trace(o);
    }();
    return trace;
}

void BM_ObservePredict(benchmark::State& state, const std::string& model) {
    const Trace& trace = input_trace();
    auto predictor = make_predictor(model);
    size_t i = 0;
    int64_t offset = 0;  // the trace repeats, later in time, so timestamps keep increasing
    const int64_t period = trace.samples.back().t_ns + 13'888'889;
    for (auto _ : state) {
        PoseSample s = trace.samples[i];
        s.t_ns += offset;
        predictor->observe(s);
        benchmark::DoNotOptimize(predictor->predict(s.t_ns + 30'000'000));
        if (++i == trace.samples.size()) i = 0, offset += period;
    }
    state.SetItemsProcessed(state.iterations());
    state.SetLabel(model + (model == default_predictor_model() ? " [default]" : ""));
}

int register_all() {
    for (const auto& m : predictor_models())
        benchmark::RegisterBenchmark(("observe_predict/" + m.name).c_str(), BM_ObservePredict, m.name);
    return 0;
}
const int registered = register_all();

}  // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("input", std::filesystem::exists(kHeadsetLog) ? "headset_quest2_traj2.csv"
                                                                               : "synthetic look-around 72 Hz");
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
