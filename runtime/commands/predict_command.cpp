// parallax predict: scores pose predictors on a trace (docs/tracking.md, "Prediction").
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "runtime/commands/command.hpp"
#include "base/input_error.hpp"
#include "base/atomic_file.hpp"
#include "tracking/prediction_evaluator.hpp"
#include "tracking/prediction_report.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/trace_reader.hpp"

namespace parallax {
namespace {

struct PredictOptions {
    std::string trace;
    std::vector<double> horizons_ms{10, 20, 30, 50};
    std::string model;
    std::string report;
    bool list_models = false;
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

int run_predict(const PredictOptions& o) {
    if (o.list_models) {
        list_models();
        return 0;
    }
    if (o.trace.empty()) throw InputError("predict: --trace is required (or --list-models)");
    const Trace trace = read_trace_file(o.trace);
    const auto results = evaluate_predictors(trace, models_to_run(o.model), o.horizons_ms);
    std::printf("%s: %zu samples\n%s", o.trace.c_str(), trace.samples.size(), prediction_table(results).c_str());
    if (!o.report.empty())
        write_file_atomic(o.report, prediction_report_json(o.trace, trace.samples.size(), results).dump(2) + "\n");
    return 0;
}

}  // namespace

void register_predict_command(CLI::App& app, CommandResult& result) {
    auto opts = std::make_shared<PredictOptions>();
    CLI::App* cmd = app.add_subcommand("predict", "Evaluate head-pose predictors on a trace");
    cmd->add_option("--trace", opts->trace, "trace CSV (t_ns,px,py,pz,qx,qy,qz,qw)");
    cmd->add_option("--horizon-ms", opts->horizons_ms, "prediction horizons, comma separated")->delimiter(',');
    cmd->add_option("--model", opts->model, "one model to compare with hold (see --list-models)");
    cmd->add_option("--report", opts->report, "write the results as JSON here");
    cmd->add_flag("--list-models", opts->list_models, "list the predictor models and the default");
    cmd->callback([opts, &result] { result.exit_code = run_predict(*opts); });
}

}  // namespace parallax
