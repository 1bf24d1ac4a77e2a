// `parallax predict` as a user runs it, and its plot: several traces give per-trace and
// pooled tables and JSON and a PNG beside the JSON whose title, panels, axis names, ticks
// and legend are drawn where the layout puts them and cover nothing else; a bad trace in
// the list exits 2 with one line naming it and writes nothing.
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <stb_image.h>

#include "runtime/prediction_plot.hpp"
#include "tests/cli_output.hpp"
#include "tests/cli_testing.hpp"
#include "tracking/predictor_registry.hpp"
#include "tracking/trace_synth.hpp"
#include "tracking/trace_writer.hpp"

namespace parallax {
namespace {

namespace fs = std::filesystem;
using testing::fresh_dir;
using testing::run_parallax;
using testing::slurp;

bool overlaps(const PlotRect& a, const PlotRect& b) {
    return a.left <= b.right && b.left <= a.right && a.top <= b.bottom && b.top <= a.bottom;
}

std::vector<PredictionResult> sample_results() {
    std::vector<PredictionResult> r;
    for (const char* m : {"hold", "imm", "lsq-accel"})
        for (double h : {10.0, 20.0, 30.0, 50.0}) {
            PredictionResult x;
            x.model = m;
            x.horizon_ms = h;
            const double k = std::string(m) == "hold" ? 1.0 : 0.4;
            x.angular_deg.p50 = k * 0.02 * h;
            x.angular_deg.p99 = k * 0.1 * h;
            r.push_back(x);
        }
    return r;
}

fs::path synth(const fs::path& dir, const char* kind, int seed) {
    SynthOptions o;
    o.kind = kind;
    o.seconds = 3;
    o.seed = static_cast<uint64_t>(seed);
    const fs::path p = dir / (std::string(kind) + ".csv");
    write_trace_file(p.string(), synthesize_trace(o));
    return p;
}

TEST(PredictionPlot, LabelsAreDrawnWhereTheLayoutPutsThemAndOverlapNothing) {
    const auto results = sample_results();
    const std::string title = "Prediction error vs horizon: test";
    const PredictionPlotLayout l = layout_prediction_plot(results, title);
    const RgbaImage image = draw_prediction_plot(results, title);
    std::vector<PlotRect> labels = {l.title, l.legend};
    for (int k = 0; k < 2; ++k) {
        labels.push_back(l.panel_titles[k]);
        labels.push_back(l.x_labels[k]);
        labels.push_back(l.y_labels[k]);
        EXPECT_FALSE(overlaps(l.plots[k], l.legend)) << "panel " << k;
        EXPECT_GT(inked_pixels(image, l.x_labels[k]), 50u) << "x label " << k;
        EXPECT_GT(inked_pixels(image, l.y_labels[k]), 50u) << "y label " << k;
        EXPECT_GT(inked_pixels(image, l.panel_titles[k]), 50u) << "panel title " << k;
    }
    EXPECT_FALSE(overlaps(l.plots[0], l.plots[1]));
    EXPECT_GT(inked_pixels(image, l.title), 100u);
    EXPECT_GT(inked_pixels(image, l.legend), 300u);
    ASSERT_GE(l.tick_labels.size(), 12u);  // x and y ticks of both panels
    for (const PlotRect& t : l.tick_labels) EXPECT_GT(inked_pixels(image, t), 0u);
    labels.insert(labels.end(), l.tick_labels.begin(), l.tick_labels.end());
    for (size_t i = 0; i < labels.size(); ++i)
        for (size_t j = i + 1; j < labels.size(); ++j)
            EXPECT_FALSE(overlaps(labels[i], labels[j])) << "labels " << i << " and " << j << " overlap";
}

TEST(PredictionPlot, RefusesNoResultsAndNonFiniteErrors) {
    EXPECT_THROW(layout_prediction_plot({}, "t"), std::invalid_argument);
    auto r = sample_results();
    r[3].angular_deg.p99 = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(draw_prediction_plot(r, "t"), std::invalid_argument);
}

TEST(PredictCli, ListModelsShowsEveryModelAndTheDefault) {
    const fs::path dir = fresh_dir("predict_list");
    const auto run = run_parallax("predict --list-models", dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    for (const auto& m : predictor_models()) EXPECT_NE(run.out.find(m.name), std::string::npos) << m.name;
    EXPECT_NE(run.out.find(default_predictor_model() + " "), std::string::npos);
    EXPECT_NE(run.out.find("[default]"), std::string::npos);
}

TEST(PredictCli, SeveralTracesGivePerTraceAndPooledResultsAndAPlotBesideTheJson) {
    const fs::path dir = fresh_dir("predict_multi");
    const fs::path a = synth(dir, "look-around", 1), b = synth(dir, "fast-turns", 2);
    const auto run = run_parallax("predict --trace '" + a.string() + "," + b.string() +
                                      "' --horizon-ms 10,30 --report '" + (dir / "r.json").string() + "'",
                                  dir);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("pooled (2 traces)"), std::string::npos) << run.out;
    const auto json = nlohmann::json::parse(slurp(dir / "r.json"));
    EXPECT_EQ(json["default_model"], default_predictor_model());
    ASSERT_EQ(json["traces"].size(), 2u);
    const size_t na = json["traces"][0]["samples"], nb = json["traces"][1]["samples"];
    EXPECT_EQ(json["pooled"]["samples"].get<size_t>(), na + nb);
    // Every model at both horizons; pooled counts are the sums of the traces' counts.
    const size_t rows = predictor_models().size() * 2;
    ASSERT_EQ(json["pooled"]["results"].size(), rows);
    for (size_t i = 0; i < rows; ++i) {
        const size_t ca = json["traces"][0]["results"][i]["angular_deg"]["count"];
        const size_t cb = json["traces"][1]["results"][i]["angular_deg"]["count"];
        EXPECT_EQ(json["pooled"]["results"][i]["angular_deg"]["count"].get<size_t>(), ca + cb);
    }
    int w = 0, h = 0, c = 0;
    unsigned char* png = stbi_load((dir / "r.png").c_str(), &w, &h, &c, 4);
    ASSERT_NE(png, nullptr) << "r.png beside r.json";
    stbi_image_free(png);
    EXPECT_GT(w, 800);
    EXPECT_GT(h, 400);
}

TEST(PredictCli, ABadTraceInTheListExitsTwoNamingItAndWritesNothing) {
    const fs::path dir = fresh_dir("predict_bad");
    const fs::path good = synth(dir, "look-around", 1), bad = dir / "bad.csv";
    {
        std::ofstream f(bad);
        f << "t_ns,px,py,pz,qx,qy,qz,qw\n0,0,0,0,0,0,0,1\n1000,0,0,0,nan,0,0,1\n";
    }
    const auto run = run_parallax("predict --trace '" + good.string() + "," + bad.string() + "' --report '" +
                                      (dir / "r.json").string() + "'",
                                  dir);
    EXPECT_EQ(run.exit_code, 2);
    EXPECT_NE(run.err.find("bad.csv:3"), std::string::npos) << run.err;
    EXPECT_EQ(testing::line_count(run.err), 1) << run.err;
    EXPECT_FALSE(fs::exists(dir / "r.json"));
    EXPECT_FALSE(fs::exists(dir / "r.png"));
}

}  // namespace
}  // namespace parallax
