#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include <stb_image.h>

#include <nlohmann/json.hpp>

#include "runtime/frame/frame_time_plot.hpp"
#include "runtime/frame/replay_report.hpp"
#include "runtime/frame/trace_event_timeline.hpp"
#include "base/input_error.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::kMs;
using test::LoopRig;
using test::ScriptedCost;

namespace fs = std::filesystem;

// A per-test scratch directory, removed afterwards.
class ScratchDir {
public:
    ScratchDir() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        path_ = fs::temp_directory_path() /
                (std::string("parallax_frame_") + info->test_suite_name() + "_" + info->name());
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~ScratchDir() { fs::remove_all(path_); }
    const fs::path& path() const { return path_; }

private:
    fs::path path_;
};

nlohmann::json read_json(const fs::path& path) {
    std::ifstream in(path);
    return nlohmann::json::parse(in);
}

// A realtime run with a governor, a spike and a step, so the summary has misses,
// several quality levels and varied latency in it.
FrameLoopResult eventful_run() {
    static const FrameLoopResult result = [] {
        LoopRig rig(90.0, [](int64_t index, double scale) {
            const double full_ms = index < 200 ? 6.0 : 20.0;
            const int64_t spike = index == 100 ? 8 * kMs : 0;
            return ScriptedCost{1 * kMs + spike, static_cast<int64_t>(full_ms * scale * scale * 1e6)};
        });
        BudgetGovernor governor;
        return rig.run(450, &governor);
    }();
    return result;
}

ReplayReport eventful_report() {
    const FrameLoopResult run = eventful_run();
    ReplayReport report;
    report.mode = "realtime";
    report.refresh_hz = 90.0;
    report.duration_s = static_cast<double>(run.end_ns - run.start_ns) * 1e-9;
    report.hmd = "rift-cv1";
    report.scene = "default";
    report.trace = "default";
    report.passes = {"forward", "distortion"};
    report.governor = run.governor;
    report.frames = run.frames;
    report.extra["timewarp"] = true;
    return report;
}

TEST(Percentiles, InterpolateBetweenClosestRanks) {
    std::vector<double> values;
    for (int i = 100; i >= 1; --i) values.push_back(i);
    values.push_back(std::numeric_limits<double>::quiet_NaN());  // ignored
    const Percentiles p = percentiles(values);
    EXPECT_DOUBLE_EQ(p.p50, 50.5);
    EXPECT_DOUBLE_EQ(p.p95, 95.05);
    EXPECT_DOUBLE_EQ(p.p99, 99.01);
    EXPECT_DOUBLE_EQ(p.max, 100.0);
    const Percentiles one = percentiles({7.0});
    EXPECT_DOUBLE_EQ(one.p50, 7.0);
    EXPECT_DOUBLE_EQ(one.p99, 7.0);
    EXPECT_TRUE(std::isnan(percentiles({}).p50));
}

TEST(ReplayReport, HasTheIssueShape) {
    const nlohmann::json json = to_json(eventful_report());
    for (const char* key : {"mode", "hmd", "scene", "trace"}) EXPECT_TRUE(json[key].is_string()) << key;
    for (const char* key : {"refresh_hz", "frames", "duration_s", "missed_frames", "missed_frame_pct"}) {
        EXPECT_TRUE(json[key].is_number()) << key;
    }
    for (const char* key : {"p50", "p95", "p99", "max"}) EXPECT_TRUE(json["frame_time_ms"][key].is_number());
    for (const char* block : {"motion_to_photon_ms", "prediction_error_deg", "display_error_deg"}) {
        EXPECT_TRUE(json[block]["p50"].is_number()) << block;
        EXPECT_TRUE(json[block]["p99"].is_number()) << block;
    }
    EXPECT_EQ(json["passes"], nlohmann::json({"forward", "distortion"}));
    ASSERT_TRUE(json["governor"].is_array());
    ASSERT_GE(json["governor"].size(), 2u);
    for (const auto& change : json["governor"]) {
        EXPECT_TRUE(change["frame"].is_number_integer());
        EXPECT_TRUE(change["level"].is_number_integer());
        EXPECT_TRUE(change["resolution_scale"].is_number());
        EXPECT_TRUE(change["reason"].is_string());
    }
    ASSERT_EQ(json["per_frame"].size(), json["frames"].get<size_t>());
    const auto& frame = json["per_frame"][0];
    for (const char* key : {"index", "wake_ns", "pose_sample_ns", "predicted_display_ns", "display_ns",
                            "quality_level"}) {
        EXPECT_TRUE(frame[key].is_number_integer()) << key;
    }
    for (const char* key : {"cpu_ms", "gpu_ms", "resolution_scale"}) EXPECT_TRUE(frame[key].is_number()) << key;
    EXPECT_TRUE(frame["missed"].is_boolean());
    EXPECT_EQ(json["timewarp"], true);  // extra fields merged at the top level
}

TEST(ReplayReport, NumbersAreConsistentWithItsOwnPerFrameRecords) {
    const ScratchDir dir;
    const fs::path path = dir.path() / "report.json";
    write_replay_report(path, eventful_report());
    const nlohmann::json json = read_json(path);  // what a reader sees, after rounding to text

    std::vector<double> frame_ms, mtp_ms, prediction, display;
    int64_t missed = 0;
    for (const auto& f : json["per_frame"]) {
        frame_ms.push_back(f["frame_ms"]);
        mtp_ms.push_back(static_cast<double>(f["display_ns"].get<int64_t>() - f["pose_sample_ns"].get<int64_t>()) * 1e-6);
        prediction.push_back(f["prediction_error_deg"]);
        display.push_back(f["display_error_deg"]);
        missed += f["missed"].get<bool>();
        EXPECT_GE(f["display_ns"].get<int64_t>(), f["predicted_display_ns"].get<int64_t>());
        EXPECT_EQ(f["missed"].get<bool>(), f["display_ns"] != f["predicted_display_ns"]);
    }
    EXPECT_GT(missed, 0);  // the run is eventful
    EXPECT_EQ(json["missed_frames"].get<int64_t>(), missed);
    EXPECT_NEAR(json["missed_frame_pct"].get<double>(), 100.0 * missed / static_cast<double>(frame_ms.size()), 1e-9);
    const Percentiles ft = percentiles(frame_ms);
    EXPECT_NEAR(json["frame_time_ms"]["p50"].get<double>(), ft.p50, 1e-9);
    EXPECT_NEAR(json["frame_time_ms"]["p99"].get<double>(), ft.p99, 1e-9);
    EXPECT_NEAR(json["frame_time_ms"]["max"].get<double>(), ft.max, 1e-9);
    EXPECT_NEAR(json["motion_to_photon_ms"]["p99"].get<double>(), percentiles(mtp_ms).p99, 1e-9);
    EXPECT_NEAR(json["prediction_error_deg"]["p50"].get<double>(), percentiles(prediction).p50, 1e-9);
    EXPECT_NEAR(json["display_error_deg"]["p99"].get<double>(), percentiles(display).p99, 1e-9);
    // Governor log and per-frame quality agree: each frame runs at the last change before it.
    const auto& changes = json["governor"];
    for (const auto& f : json["per_frame"]) {
        int level = 0;
        for (const auto& c : changes) {
            if (c["frame"].get<int64_t>() < f["index"].get<int64_t>()) level = c["level"];
        }
        ASSERT_EQ(f["quality_level"].get<int>(), level) << f["index"];
    }
}

TEST(ReplayReport, WritesAtomicallyAndNamesABadPath) {
    const ScratchDir dir;
    const fs::path path = dir.path() / "report.json";
    write_replay_report(path, eventful_report());
    EXPECT_TRUE(fs::exists(path));
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1) << "only the report remains";
    EXPECT_NO_THROW(read_json(path));
    try {
        write_replay_report(dir.path() / "missing" / "report.json", eventful_report());
        FAIL() << "expected InputError";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("missing/report.json"), std::string::npos);
    }
}

TEST(ReplayReport, UnknownErrorsAreNull) {
    ReplayReport report;
    report.frames.resize(3);  // default records: no ground truth
    const nlohmann::json json = to_json(report);
    EXPECT_TRUE(json["prediction_error_deg"]["p50"].is_null());
    EXPECT_TRUE(json["per_frame"][0]["display_error_deg"].is_null());
}

TEST(TraceEventTimeline, ParsesAsChromeTraceEvents) {
    const ScratchDir dir;
    const FrameLoopResult run = eventful_run();
    const fs::path path = dir.path() / "timeline.json";
    write_trace_timeline(path, run.frames, run.start_ns, run.refresh_period_ns);
    const nlohmann::json json = read_json(path);
    ASSERT_TRUE(json["traceEvents"].is_array());
    std::set<std::string> phases, tracks;
    size_t slices = 0;
    for (const auto& event : json["traceEvents"]) {
        ASSERT_TRUE(event["ph"].is_string());
        ASSERT_TRUE(event["name"].is_string());
        ASSERT_TRUE(event["pid"].is_number_integer());
        const std::string ph = event["ph"];
        phases.insert(ph);
        if (ph == "M" && event["name"] == "thread_name") tracks.insert(event["args"]["name"].get<std::string>());
        if (ph == "X") {
            ++slices;
            ASSERT_TRUE(event["ts"].is_number());
            ASSERT_TRUE(event["dur"].is_number());
            EXPECT_GE(event["dur"].get<double>(), 0.0);
            EXPECT_GE(event["ts"].get<double>(), 0.0);  // nothing before the loop started
        }
    }
    EXPECT_EQ(phases, (std::set<std::string>{"M", "X", "i", "C"}));
    EXPECT_EQ(tracks, (std::set<std::string>{"CPU", "GPU", "Display"}));
    // cpu, predict, render, gpu (scripted: no device timestamps, one synthesised slice) per
    // frame, and one display slice per refresh from the first frame's until the last
    // frame's run out: repeats of a frame are on the panel too.
    const int64_t shown_refreshes =
        (run.frames.back().vsync_ns - run.frames.front().vsync_ns) / run.refresh_period_ns + run.frames.back().divisor;
    EXPECT_EQ(slices, run.frames.size() * 4 + size_t(shown_refreshes));
}

TEST(TraceEventTimeline, GpuSlicesComeFromThePassesTimestampsNestedInTheirSubmit) {
    std::vector<FrameRecord> frames(1);
    FrameRecord& f = frames[0];
    f.wake_ns = 1000'000;
    f.pose_sample_ns = 1100'000;
    f.render_begin_ns = 1200'000;
    f.ready_ns = 9000'000;
    f.vsync_ns = 11'000'000;
    f.display_ns = 18'000'000;
    f.gpu_passes = {{"forward", 0, 2000'000, 5000'000}, {"distortion", 1, 6000'000, 7000'000},
                    {"display_encode", 1, 7000'000, 8000'000}};
    const nlohmann::json json = trace_timeline_json(frames, 0, 11'111'111, {{"panel", "native"}});
    EXPECT_EQ(json["otherData"]["panel"], "native");
    std::map<std::string, std::pair<double, double>> gpu;
    for (const auto& e : json["traceEvents"])
        if (e["ph"] == "X" && e["tid"] == 2) gpu[e["name"]] = {e["ts"].get<double>(), e["dur"].get<double>()};
    ASSERT_EQ(gpu.size(), 5u);  // two submits, three passes
    EXPECT_EQ(gpu.at("forward 0"), std::make_pair(2000.0, 3000.0));
    EXPECT_EQ(gpu.at("submit 0 frame 0"), std::make_pair(2000.0, 3000.0));
    EXPECT_EQ(gpu.at("submit 1 frame 0"), std::make_pair(6000.0, 2000.0));
    EXPECT_EQ(gpu.at("display_encode 0"), std::make_pair(7000.0, 1000.0));
}

TEST(FrameTimePlot, WritesAPngOfTheRequestedSizeWithTheCurvesOnIt) {
    const ScratchDir dir;
    const FrameLoopResult run = eventful_run();
    const fs::path path = dir.path() / "frame_time.png";
    FrameTimePlotOptions options;
    options.width = 640;
    options.height = 480;
    options.refresh_period_ms = 1e3 / 90.0;
    options.budget_ms = 1e3 / 90.0 - 2.0;
    write_frame_time_plot(path, run.frames, options);
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator{}), 1) << "only the plot remains";

    int width = 0, height = 0, channels = 0;
    unsigned char* pixels = stbi_load(path.c_str(), &width, &height, &channels, 4);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    EXPECT_EQ(width, 640);
    EXPECT_EQ(height, 480);
    size_t drawn = 0, blue = 0, red = 0;
    for (int i = 0; i < width * height; ++i) {
        const unsigned char* p = pixels + 4 * i;
        if (p[0] != kPlotBackground[0] || p[1] != kPlotBackground[1] || p[2] != kPlotBackground[2]) ++drawn;
        if (p[0] == 30 && p[1] == 90 && p[2] == 200) ++blue;   // frame time
        if (p[0] == 210 && p[1] == 40 && p[2] == 40) ++red;    // refresh line
    }
    stbi_image_free(pixels);
    EXPECT_GT(drawn, 2'000u);
    EXPECT_GT(blue, 500u);  // a line across 600 columns
    EXPECT_GT(red, 100u);
    EXPECT_LT(drawn, static_cast<size_t>(width * height) / 2);  // a chart, not a fill
}

// Text is what makes a plot readable; each label is looked for where it is drawn, and the
// image without it (the same plot, label text empty) must have less ink there.
TEST(FrameTimePlot, HasATitleAxisNamesTickValuesAndALegend) {
    const FrameLoopResult run = eventful_run();
    FrameTimePlotOptions options;
    options.refresh_period_ms = 1e3 / 90.0;
    options.budget_ms = 1e3 / 90.0 - 2.0;
    options.subtitle = "subtitle";
    const FrameTimePlotLayout layout = frame_time_plot_layout(options);
    const RgbaImage with_title = draw_frame_time_plot(run.frames, options);
    options.title.clear();
    const RgbaImage without_title = draw_frame_time_plot(run.frames, options);
    EXPECT_GT(inked_pixels(with_title, layout.title), 150u) << "title pixels in the title row";
    EXPECT_EQ(inked_pixels(without_title, layout.title), 0u);
    // Tick values and the vertical axis names left of each panel; the frame axis's name
    // under the last; legends right of the panels; no panel overlaps the next.
    for (const PlotRect& panel : {layout.frame_time, layout.scale, layout.cadence}) {
        EXPECT_GT(inked_pixels(with_title, {0, panel.top, panel.left - 2, panel.bottom}), 100u);
        EXPECT_GT(inked_pixels(with_title, {panel.right + 20, panel.top, options.width - 1, panel.top + 30}), 100u);
    }
    EXPECT_LT(layout.frame_time.bottom, layout.scale.top);
    EXPECT_LT(layout.scale.bottom, layout.cadence.top);
    EXPECT_GT(inked_pixels(with_title, layout.x_axis_label), 100u);
}

TEST(FrameTimePlot, MarksAModeSwitch) {
    const FrameLoopResult run = eventful_run();
    FrameTimePlotOptions options;
    options.cadence_panel = false;
    options.scale_panel = false;
    const FrameTimePlotLayout layout = frame_time_plot_layout(options);
    const RgbaImage plain = draw_frame_time_plot(run.frames, options);
    options.markers = {{225.0, "two-pass from here"}};
    const RgbaImage marked = draw_frame_time_plot(run.frames, options);
    const int x = (layout.frame_time.left + layout.frame_time.right) / 2;  // frame 225 of 450
    const PlotRect label{x, layout.frame_time.top, x + 250, layout.frame_time.top + 22};
    EXPECT_GT(inked_pixels(marked, label), inked_pixels(plain, label) + 100);
    size_t dark = 0;
    for (int y = layout.frame_time.top; y <= layout.frame_time.bottom; ++y) {
        const uint8_t* p = &marked.pixels[(size_t(y) * size_t(marked.width) + size_t(x)) * 4];
        dark += p[0] == 20 && p[1] == 20 && p[2] == 20;
    }
    EXPECT_GT(dark, size_t(layout.frame_time.bottom - layout.frame_time.top) / 3) << "a dashed line across the panel";
}

TEST(FrameTimePlot, RejectsATinyImage) {
    FrameTimePlotOptions options;
    options.width = 10;
    EXPECT_THROW(draw_frame_time_plot({}, options), std::invalid_argument);
}

}  // namespace
}  // namespace parallax
