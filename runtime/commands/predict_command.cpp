// parallax predict: scores pose predictors on one or several traces, and reruns the
// parameter search of the Kalman family (docs/tracking.md, "Prediction").
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "runtime/commands/command.hpp"
#include "base/input_error.hpp"
#include "runtime/output_files.hpp"
#include "runtime/prediction_plot.hpp"
#include "tracking/prediction_evaluator.hpp"
#include "tracking/prediction_report.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/predictor_tuning.hpp"
#include "tracking/trace_reader.hpp"

namespace parallax {
namespace {

struct PredictOptions {
    std::vector<std::string> traces;
    std::vector<double> horizons_ms{10, 20, 30, 50};
    std::string model;
    std::string report;
    std::string plot;
    bool list_models = false;
    bool tune = false;
    std::vector<std::string> tune_models;
};

void list_models() {
    for (const auto& m : predictor_models())
        std::printf("%-22s %s%s\n", m.name.c_str(), m.description.c_str(),
                    m.name == default_predictor_model() ? "  [default]" : "");
}

// hold first (the baseline), then the requested model, or the default and all others.
std::vector<std::string> models_to_run(const std::string& requested) {
    std::vector<std::string> models = {"hold"};
    if (!requested.empty()) {
        make_predictor(requested);  // validates the name with a clear InputError
        if (requested != "hold") models.push_back(requested);
        return models;
    }
    models.push_back(default_predictor_model());
    for (const auto& m : predictor_models())
        if (m.name != "hold" && m.name != default_predictor_model()) models.push_back(m.name);
    return models;
}

// The PNG goes beside the JSON: same name, .png.
std::filesystem::path plot_path(const PredictOptions& o) {
    if (!o.plot.empty()) return o.plot;
    if (o.report.empty()) return {};
    return std::filesystem::path(o.report).replace_extension(".png");
}

std::vector<Trace> read_traces(const std::vector<std::string>& files) {
    std::vector<Trace> traces;
    for (const std::string& f : files) traces.push_back(read_trace_file(f));  // InputError names file:line
    return traces;
}

std::vector<const Trace*> pointers(const std::vector<Trace>& traces) {
    std::vector<const Trace*> p;
    for (const Trace& t : traces) p.push_back(&t);
    return p;
}

int run_evaluation(const PredictOptions& o) {
    const std::vector<Trace> traces = read_traces(o.traces);
    const MultiTraceResults r = evaluate_predictors_on(pointers(traces), models_to_run(o.model), o.horizons_ms);
    size_t total = 0;
    for (size_t i = 0; i < traces.size(); ++i) {
        std::printf("%s: %zu samples\n%s", o.traces[i].c_str(), traces[i].samples.size(),
                    prediction_table(r.per_trace[i]).c_str());
        total += traces[i].samples.size();
    }
    if (traces.size() > 1)
        std::printf("pooled (%zu traces): %zu samples\n%s", traces.size(), total, prediction_table(r.pooled).c_str());
    const nlohmann::json report =
        traces.size() == 1 ? prediction_report_json(o.traces[0], total, r.pooled)
                           : multi_trace_report_json(o.traces, [&] {
                                 std::vector<size_t> n;
                                 for (const Trace& t : traces) n.push_back(t.samples.size());
                                 return n;
                             }(), r.per_trace, r.pooled);
    OutputFiles files;
    if (!o.report.empty()) files.add(o.report, [&](const std::filesystem::path& p) { write_json_file(p, report); });
    const std::filesystem::path png = plot_path(o);
    if (!png.empty()) {
        const std::string title = traces.size() == 1
                                      ? "Prediction error vs horizon: " + std::filesystem::path(o.traces[0]).filename().string()
                                      : "Prediction error vs horizon, pooled over " + std::to_string(traces.size()) + " traces";
        files.add(png, [&r, title](const std::filesystem::path& p) { write_prediction_plot(p, r.pooled, title); });
    }
    files.commit();
    return 0;
}

void print_score(const ModelScore& s, const std::vector<std::string>& traces) {
    std::printf("  %-16s measure %.4f\n", s.model.c_str(), s.mean);
    for (size_t i = 0; i < s.per_trace.size(); ++i) {
        const TraceScore& t = s.per_trace[i];
        std::printf("    %-44s %.4f  (p50@30 %.3f  p99@30 %.3f  p99@50 %.3f  10/20 ms penalty %.4f)\n",
                    std::filesystem::path(traces[i]).filename().c_str(), t.score, t.p50_30, t.p99_30, t.p99_50,
                    t.short_penalty);
    }
}

int run_tune(const PredictOptions& o) {
    const std::vector<Trace> traces = read_traces(o.traces);
    const PredictorScorer scorer(pointers(traces));
    const std::vector<std::string> models = o.tune_models.empty() ? tunable_models() : o.tune_models;
    nlohmann::json out = {{"traces", o.traces}, {"measure", "docs/tracking.md, Choosing the parameters"}};
    nlohmann::json tuned = nlohmann::json::array();
    for (const std::string& m : models) {
        model_params(m);  // InputError for a model without parameters
        const TuningResult r = tune_model(m, scorer);
        std::printf("%s: measure %.4f -> %.4f after %d evaluations\n", m.c_str(), r.start_measure, r.best.mean,
                    r.evaluations);
        print_score(r.best, o.traces);
        nlohmann::json params = nlohmann::json::object();
        for (const TunableParam& p : r.params) {
            std::printf("    {\"%s\", %.6g, %g, %g, %s},\n", p.name.c_str(), p.value, p.lo, p.hi,
                        p.log_scale ? "true" : "false");
            params[p.name] = p.value;
        }
        nlohmann::json steps = nlohmann::json::array();
        for (const TuningStep& s : r.accepted) steps.push_back({{"param", s.param}, {"value", s.value}, {"measure", s.measure}});
        tuned.push_back({{"model", m}, {"start_measure", r.start_measure}, {"measure", r.best.mean},
                         {"evaluations", r.evaluations}, {"params", params}, {"accepted_steps", steps}});
    }
    out["tuned"] = tuned;
    // Every registered model by the same measure, with the committed parameters: the
    // default is the one with the lowest.
    std::printf("measure of every model (committed parameters; lower is better, hold = 1):\n");
    nlohmann::json ranking = nlohmann::json::array();
    for (const auto& info : predictor_models()) {
        auto p = make_predictor(info.name);
        const ModelScore s = scorer.score(info.name, *p);
        print_score(s, o.traces);
        nlohmann::json per = nlohmann::json::array();
        for (const TraceScore& t : s.per_trace)
            per.push_back({{"score", t.score}, {"p50_30", t.p50_30}, {"p99_30", t.p99_30}, {"p99_50", t.p99_50},
                           {"short_penalty", t.short_penalty}});
        ranking.push_back({{"model", info.name}, {"measure", s.mean}, {"per_trace", per}});
    }
    out["committed_ranking"] = ranking;
    out["default_model"] = default_predictor_model();
    if (!o.report.empty()) {
        OutputFiles files;
        files.add(o.report, [&](const std::filesystem::path& p) { write_json_file(p, out); });
        files.commit();
    }
    return 0;
}

int run_predict(const PredictOptions& o) {
    if (o.list_models) {
        list_models();
        return 0;
    }
    if (o.traces.empty()) throw InputError("predict: --trace is required (or --list-models)");
    return o.tune ? run_tune(o) : run_evaluation(o);
}

}  // namespace

void register_predict_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<PredictOptions>();
    CLI::App* cmd = app.add_subcommand("predict", "Evaluate head-pose predictors on traces, or tune their parameters");
    cmd->add_option("--trace", opts->traces, "trace CSVs (t_ns,px,py,pz,qx,qy,qz,qw), comma separated")->delimiter(',');
    cmd->add_option("--horizon-ms", opts->horizons_ms, "prediction horizons, comma separated")->delimiter(',');
    cmd->add_option("--model", opts->model, "one model to compare with hold (see --list-models)");
    cmd->add_option("--report", opts->report, "write the results as JSON here (and the plot beside it, .png)");
    cmd->add_option("--plot", opts->plot, "write the error-vs-horizon plot here instead (PNG)");
    cmd->add_flag("--list-models", opts->list_models, "list the predictor models and the default");
    cmd->add_flag("--tune", opts->tune, "rerun the parameter search of the Kalman models on the traces");
    cmd->add_option("--tune-model", opts->tune_models, "with --tune: only these models (kalman-cv, kalman-ca, imm)")
        ->delimiter(',');
    cmd->callback([opts, &result] { result.exit_code = run_predict(*opts); });
}

}  // namespace parallax
