// The replay pipeline with a real renderer (lavapipe, validation on, 64x64 per eye): the
// frame loop around ReplayWork, its report, offline determinism and what timewarp buys.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>

#include <gtest/gtest.h>

#include "runtime/frame/clock.hpp"
#include "runtime/frame/frame_loop.hpp"
#include "runtime/frame/replay_report.hpp"
#include "runtime/frame/simulated_display.hpp"
#include "render/graph/render_graph.hpp"
#include "runtime/governor_knobs.hpp"
#include "runtime/replay_quality.hpp"
#include "runtime/replay_session.hpp"
#include "runtime/replay_work.hpp"
#include "runtime/scene_setup.hpp"
#include "tests/render/render_testing.hpp"
#include "runtime/shading_rate_knob.hpp"
#include "tracking/trace_synth.hpp"

namespace parallax {
namespace {

constexpr int64_t kMs = 1'000'000;

HmdProfile tiny_hmd() {
    const EyeFov fov{-0.7f, 0.7f, 0.7f, -0.7f};
    HmdProfile hmd = testing::small_hmd(64, 64, fov, fov);
    hmd.refresh_hz = 90.0;
    hmd.photon_latency_ms = 2.0;
    return hmd;
}

Trace synth(const std::string& kind, double seconds) {
    SynthOptions o;
    o.kind = kind;
    o.seconds = seconds;
    o.seed = 3;
    o.noise_deg = 0.0;
    o.noise_mm = 0.0;
    return synthesize_trace(o);
}

struct ReplayResult {
    FrameLoopResult loop;
    std::vector<StereoImages> captured;
    std::vector<int64_t> captured_index;
    std::vector<double> timewarp_deg;
    std::vector<std::string> pass_names;
    std::vector<double> refresh_error_deg;
};

struct ReplaySetup {
    FrameLoopMode mode = FrameLoopMode::offline;
    bool timewarp = true;
    double seconds = 1.0;
    int64_t capture_interval_ns = 0;
    std::string trace_kind = "look-around";
    double refresh_hz = 0.0;  // 0: the headset's 90 Hz
    bool divisor_lock = true;
    bool governor = true;  // false: fixed quality, which is the lock's floor
    std::string predictor;  // empty: the default (predictor_registry.hpp)
    // When set, time is a ManualClock (the display-clock double) and each frame's render
    // advances it by this many ns: the real renderer draws every frame, the machine's load
    // does not decide what the loop sees.
    std::function<int64_t(int64_t frame)> scripted_render_ns;
};

// The real replay work with its render() taking a scripted time on a ManualClock.
class ScriptedTimeWork final : public FrameWork {
public:
    ScriptedTimeWork(FrameWork& work, ManualClock& clock, std::function<int64_t(int64_t)> cost)
        : work_(work), clock_(clock), cost_(std::move(cost)) {}
    void cpu_work_before_pose(const FrameContext& frame) override {
        index_ = frame.index;
        work_.cpu_work_before_pose(frame);
    }
    void sample_pose(int64_t now_ns) override { work_.sample_pose(now_ns); }
    void predict(int64_t display_ns) override { work_.predict(display_ns); }
    double render(double resolution_scale) override {
        work_.render(resolution_scale);
        const int64_t cost = cost_(index_);
        clock_.advance(cost);
        return double(cost) * 1e-6;
    }
    FrameErrors present(const DisplayedFrame& frame) override { return work_.present(frame); }

private:
    FrameWork& work_;
    ManualClock& clock_;
    std::function<int64_t(int64_t)> cost_;
    int64_t index_ = 0;
};

class ReplayTest : public testing::VulkanTest {
protected:
    ReplayResult replay(const ReplaySetup& s) {
        const HmdProfile hmd = tiny_hmd();
        const Scene scene = load_scene_or_default("");
        RendererOptions options;
        options.stereo = StereoMode::TwoPass;  // lavapipe 22.3 multiview is wrong (multiview_probe.hpp)
        StereoRenderer renderer(ctx(), hmd, scene, options);
        SteadyClock steady_clock;
        ManualClock manual_clock(1'000'000'000);
        Clock& clock = s.scripted_render_ns ? static_cast<Clock&>(manual_clock) : steady_clock;
        SimulatedDisplay display(
            simulated_display_config(s.refresh_hz > 0 ? s.refresh_hz : hmd.refresh_hz, hmd.photon_latency_ms), clock);
        BudgetGovernor governor;

        const Trace trace = synth(s.trace_kind, s.seconds + 0.5);
        ReplayWorkConfig config;
        config.timewarp = s.timewarp;
        config.offline = s.mode == FrameLoopMode::offline;
        config.offline_warp_lead_ns = display.photon_latency_ns() + display.refresh_period_ns() / 2 + 2 * kMs;
        config.capture_interval_ns = s.capture_interval_ns;
        config.predictor = s.predictor;
        ReplayResult result;
        ReplayWork work(clock, renderer, trace, anchor_trace(trace.samples.front().pose, default_head_pose()), config,
                        [&](const CapturedFrame& frame) {
                            result.captured.push_back(frame.images);
                            result.captured_index.push_back(frame.index);
                        });
        FrameLoopConfig loop_config;
        loop_config.mode = s.mode;
        loop_config.duration_ns = std::llround(s.seconds * 1e9);
        loop_config.cadence.enabled = s.divisor_lock;
        ScriptedTimeWork scripted(work, manual_clock, s.scripted_render_ns);
        FrameWork& loop_work = s.scripted_render_ns ? static_cast<FrameWork&>(scripted) : work;
        FrameLoop loop(clock, display, loop_work, s.governor ? &governor : nullptr, loop_config);
        result.loop = loop.run();
        for (const FrameRecord& f : result.loop.frames) result.timewarp_deg.push_back(f.timewarp_deg);
        result.pass_names = renderer.pass_names();
        const int64_t first_vsync = display.next_vsync(0);
        result.refresh_error_deg = work.refresh_display_error_deg(result.loop.frames, display.refresh_period_ns(),
                                                                  display.display_time(first_vsync) - first_vsync);
        return result;
    }
};

TEST(TraceAnchor, MapsTheFirstTracePoseOntoTheStartPoseAndKeepsRelativeRotations) {
    Pose first;
    first.position = {0.1, 1.7, -0.2};
    first.orientation = glm::angleAxis(0.7, glm::normalize(glm::dvec3(0.2, 1.0, 0.1)));
    Pose later = first;
    later.orientation = glm::angleAxis(0.3, glm::dvec3(0, 1, 0)) * first.orientation;
    later.position += glm::dvec3(0.05, 0.0, 0.0);
    const Pose start = default_head_pose();
    const TraceAnchor anchor = anchor_trace(first, start);
    const Pose mapped = to_scene(anchor, first);
    EXPECT_NEAR(glm::length(mapped.position - start.position), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(glm::dot(mapped.orientation, start.orientation)), 1.0, 1e-12);
    // Rigid: distances and angles between poses survive.
    const Pose mapped_later = to_scene(anchor, later);
    EXPECT_NEAR(glm::length(mapped_later.position - mapped.position), 0.05, 1e-12);
    EXPECT_NEAR(2.0 * std::acos(std::min(1.0, std::abs(glm::dot(mapped_later.orientation, mapped.orientation)))), 0.3,
                1e-9);
}

TEST_F(ReplayTest, GovernorStepsIntoPerVertexShadingAfterTheResolutionFloor) {
    const Scene scene = load_scene_or_default("");
    RendererOptions options;
    options.stereo = StereoMode::TwoPass;
    StereoRenderer renderer(ctx(), tiny_hmd(), scene, options);
    BudgetGovernor governor;
    ShadingRateKnob knob(renderer);
    governor.add_knob(knob);
    const int floor = int(default_resolution_scales().size()) - 1;
    ASSERT_EQ(governor.level_count(), floor + knob.level_count());
    governor.set_level(0, floor, "resolution floor");
    EXPECT_TRUE(std::isinf(renderer.per_vertex_beyond()));
    renderer.render(default_head_pose());
    const StereoImages per_pixel = renderer.read_back();
    governor.set_level(1, governor.level_count() - 1, "cheapest");
    EXPECT_EQ(knob.level(), knob.level_count() - 1);
    EXPECT_FLOAT_EQ(renderer.per_vertex_beyond(), ShadingRateKnob::kPerVertexBeyond.back());
    renderer.render(default_head_pose());
    const StereoImages gouraud = renderer.read_back();
    // Same resolution, every instance of the default scene now shaded per vertex.
    ASSERT_EQ(per_pixel.panel[0].size(), gouraud.panel[0].size());
    EXPECT_GT(testing::max_channel_difference(per_pixel.panel[0], gouraud.panel[0]), 2);
    governor.set_level(2, 0, "full quality");
    EXPECT_TRUE(std::isinf(renderer.per_vertex_beyond()));
}

TEST_F(ReplayTest, ShortRealtimeReplayWritesAReportConsistentWithItsPerFrameRecords) {
    ReplaySetup setup;
    setup.mode = FrameLoopMode::realtime;
    setup.seconds = 1.0;
    const ReplayResult r = replay(setup);
    const std::vector<FrameRecord>& frames = r.loop.frames;
    ASSERT_GE(frames.size(), 5u);

    ReplayReport report;
    report.refresh_hz = 90.0;
    report.duration_s = setup.seconds;
    report.governor = r.loop.governor;
    report.frames = frames;
    const std::filesystem::path file = std::filesystem::path(PARALLAX_TEST_OUTPUT_DIR) / "replay_realtime.json";
    std::filesystem::create_directories(file.parent_path());
    write_replay_report(file, report);
    std::ifstream in(file);
    const nlohmann::json json = nlohmann::json::parse(in);

    const nlohmann::json& per_frame = json["per_frame"];
    ASSERT_EQ(json["frames"].get<size_t>(), per_frame.size());
    int64_t missed = 0;
    std::vector<double> frame_ms, mtp_ms, prediction, display;
    int64_t previous_display = 0;
    for (size_t i = 0; i < per_frame.size(); ++i) {
        const nlohmann::json& f = per_frame[i];
        EXPECT_EQ(f["index"].get<int64_t>(), int64_t(i));
        const int64_t wake = f["wake_ns"], sample = f["pose_sample_ns"], predicted = f["predicted_display_ns"],
                      shown = f["display_ns"];
        EXPECT_LE(wake, sample);           // sampled after the frame started...
        // A frame normally samples before its predicted display time; on a loaded machine the
        // OS can wake it too late for that, and then it misses. Either way it is shown after.
        EXPECT_TRUE(sample < predicted || f["missed"].get<bool>()) << "frame " << i;
        EXPECT_LT(sample, shown);
        EXPECT_GE(shown, predicted);       // shown when predicted, or later if it missed
        EXPECT_EQ(f["missed"].get<bool>(), shown > predicted) << "frame " << i;
        EXPECT_GT(shown, previous_display);  // one frame per refresh, never queued
        previous_display = shown;
        missed += f["missed"].get<bool>() ? 1 : 0;
        frame_ms.push_back(f["frame_ms"]);
        mtp_ms.push_back(1e-6 * double(shown - sample));
        prediction.push_back(f["prediction_error_deg"]);
        display.push_back(f["display_error_deg"]);
        EXPECT_GT(f["gpu_ms"].get<double>(), 0.0) << "frame " << i;  // timestamps measured (read() clamps backwards to 0)
    }
    EXPECT_EQ(json["missed_frames"].get<int64_t>(), missed);
    EXPECT_NEAR(json["missed_frame_pct"].get<double>(), 100.0 * double(missed) / double(per_frame.size()), 1e-9);
    EXPECT_NEAR(json["frame_time_ms"]["p50"].get<double>(), percentiles(frame_ms).p50, 1e-9);
    EXPECT_NEAR(json["frame_time_ms"]["max"].get<double>(), percentiles(frame_ms).max, 1e-9);
    EXPECT_NEAR(json["motion_to_photon_ms"]["p99"].get<double>(), percentiles(mtp_ms).p99, 1e-6);
    EXPECT_NEAR(json["prediction_error_deg"]["p99"].get<double>(), percentiles(prediction).p99, 1e-9);
    EXPECT_NEAR(json["display_error_deg"]["p50"].get<double>(), percentiles(display).p50, 1e-9);
    // Motion-to-photon is at least the photon latency plus half a refresh.
    EXPECT_GE(json["motion_to_photon_ms"]["p50"].get<double>(), 2.0 + 0.5 * 1000.0 / 90.0);

    // Each frame runs at the level of the last governor change before it.
    const nlohmann::json& changes = json["governor"];
    ASSERT_GE(changes.size(), 1u);
    for (size_t i = 0; i < per_frame.size(); ++i) {
        int level = changes[0]["level"];
        for (const nlohmann::json& c : changes)
            if (c["frame"].get<int64_t>() > 0 && c["frame"].get<int64_t>() < int64_t(i)) level = c["level"];
        EXPECT_EQ(per_frame[i]["quality_level"].get<int>(), level) << "frame " << i;
    }
}

TEST_F(ReplayTest, OfflineReplayTwiceGivesIdenticalImages) {
    ReplaySetup setup;
    setup.seconds = 1.0;
    setup.trace_kind = "fast-turns";  // a fixation, then a turn of about 100 deg within 1 s
    setup.capture_interval_ns = 1;    // every frame
    const ReplayResult a = replay(setup);
    const ReplayResult b = replay(setup);
    ASSERT_EQ(a.captured.size(), a.loop.frames.size());
    ASSERT_EQ(a.captured.size(), b.captured.size());
    ASSERT_GE(a.captured.size(), 20u);
    for (size_t i = 0; i < a.captured.size(); ++i) {
        EXPECT_EQ(a.loop.frames[i].display_ns, b.loop.frames[i].display_ns);
        EXPECT_EQ(a.loop.frames[i].pose_sample_ns, b.loop.frames[i].pose_sample_ns);
        for (int eye = 0; eye < 2; ++eye)
            EXPECT_TRUE(a.captured[i].panel[eye] == b.captured[i].panel[eye]) << "frame " << i << " eye " << eye;
    }
    // The head moved, so the frames differ from one another: the test compares real motion.
    EXPECT_FALSE(a.captured.front().panel[0] == a.captured.back().panel[0]);
    testing::save_panels(a.captured.back(), "replay_offline_last");
}

TEST_F(ReplayTest, TimewarpCutsTheRotationalErrorAtDisplayOnFastTurns) {
    ReplaySetup setup;
    setup.seconds = 2.0;
    setup.trace_kind = "fast-turns";
    // The render pose from a fixed, plain predictor: this test is about what timewarp
    // removes, and how much there is to remove depends on the predictor (a better default
    // leaves less; its own figures are predict's, docs/tracking.md).
    setup.predictor = "const-velocity";
    const ReplayResult warped = replay(setup);
    setup.timewarp = false;
    const ReplayResult unwarped = replay(setup);

    std::vector<double> before, after, without;
    for (const FrameRecord& f : warped.loop.frames) {
        before.push_back(f.prediction_error_deg);
        after.push_back(f.display_error_deg);
    }
    for (const FrameRecord& f : unwarped.loop.frames) {
        without.push_back(f.display_error_deg);
        EXPECT_EQ(f.display_error_deg, f.prediction_error_deg);  // nothing re-projected
    }
    const Percentiles p_before = percentiles(before), p_after = percentiles(after), p_without = percentiles(without);
    // Same schedule and poses offline, so the render-pose error is identical in both runs.
    EXPECT_NEAR(p_before.p99, p_without.p99, 1e-12);
    EXPECT_LT(p_after.p99, 0.7 * p_before.p99) << "p99 before " << p_before.p99 << " after " << p_after.p99;
    EXPECT_LT(p_after.p50, p_before.p50);
    EXPECT_GT(percentiles(warped.timewarp_deg).max, 0.1);  // it did rotate the image
}

}  // namespace
}  // namespace parallax

namespace parallax {
namespace {

// The GPU track of the timeline is the device's own timestamps on the loop's clock: every
// frame has one slice per pass of the frame, in order, without overlap, inside the CPU span
// that submitted and waited for them (render begin to ready).
TEST_F(ReplayTest, GpuPassSlicesAreTheDeviceTimestampsInsideTheirFramesCpuSpan) {
    ReplaySetup setup;
    setup.mode = FrameLoopMode::realtime;
    setup.seconds = 1.0;
    const ReplayResult r = replay(setup);
    ASSERT_GE(r.loop.frames.size(), 2u);
    ASSERT_FALSE(r.pass_names.empty());
    const int64_t tolerance = 100'000;  // 0.1 ms: the calibration's read-out, not the clock
    for (const FrameRecord& f : r.loop.frames) {
        ASSERT_EQ(f.gpu_passes.size(), r.pass_names.size()) << "frame " << f.index;
        for (size_t i = 0; i < f.gpu_passes.size(); ++i) {
            const GpuPassSlice& p = f.gpu_passes[i];
            EXPECT_EQ(p.pass, r.pass_names[i]) << "frame " << f.index;
            EXPECT_LT(p.begin_ns, p.end_ns) << p.pass << ", frame " << f.index;
            EXPECT_GE(p.begin_ns, f.render_begin_ns - tolerance) << p.pass << ", frame " << f.index;
            EXPECT_LE(p.end_ns, f.ready_ns + tolerance) << p.pass << ", frame " << f.index;
            if (i > 0) {
                EXPECT_GE(p.begin_ns, f.gpu_passes[i - 1].end_ns) << p.pass << ", frame " << f.index;
                EXPECT_GE(p.submit, f.gpu_passes[i - 1].submit);
            }
        }
        EXPECT_EQ(f.gpu_passes.front().submit, 0);
        EXPECT_EQ(f.gpu_passes.back().submit, 1);  // scene, then the late-latched composite
    }
}

// A frame the display cannot show every refresh at fixed quality (the lock's floor):
// 9–17 ms (seeded) at 90 Hz, on the display-clock double, with the real renderer drawing
// every frame. The loop locks to 1/2; the report says so per frame and in its cadence
// figures, which agree with the per-frame vsyncs; locked frames are predicted for the
// middle of the refreshes they are shown for. (The lock's own rules are tested in
// cadence_lock_test.cpp; this checks what the replay reports of it.)
TEST_F(ReplayTest, DivisorLockIsReportedPerFrameAndInTheCadenceFigures) {
    ReplaySetup setup;
    setup.mode = FrameLoopMode::realtime;
    setup.governor = false;
    setup.seconds = 1.0;
    setup.scripted_render_ns = [](int64_t frame) {
        uint64_t h = uint64_t(frame) * 0x9E3779B97F4A7C15ull;  // a fixed pseudo-random sequence
        h ^= h >> 29;
        return 9 * kMs + int64_t(h % uint64_t(8 * kMs));
    };
    const ReplayResult r = replay(setup);
    ASSERT_GE(r.loop.frames.size(), 5u);
    ReplayReport report;
    report.refresh_hz = setup.refresh_hz;
    report.refresh_period_ns = r.loop.refresh_period_ns;
    report.cadence = r.loop.cadence;
    report.frames = r.loop.frames;
    const nlohmann::json json = to_json(report);
    ASSERT_GE(json["cadence_lock"].size(), 2u) << "initial, then a lock: " << json["cadence_lock"].dump();
    EXPECT_EQ(json["cadence_lock"][1]["divisor"].get<int>(), 2) << json["cadence_lock"].dump();
    const int64_t period = r.loop.refresh_period_ns;
    int64_t locked = 0, without_new = 0;
    const nlohmann::json& per_frame = json["per_frame"];
    for (size_t i = 0; i < per_frame.size(); ++i) {
        const int divisor = per_frame[i]["divisor"];
        const int64_t vsync = per_frame[i]["vsync_ns"], predicted = per_frame[i]["predicted_display_ns"];
        locked += divisor > 1;
        if (!per_frame[i]["missed"].get<bool>()) {
            EXPECT_EQ(predicted, vsync + 2 * kMs + divisor * period / 2) << "frame " << i;
        }
        if (i > 0) without_new += (vsync - per_frame[i - 1]["vsync_ns"].get<int64_t>()) / period - 1;
    }
    EXPECT_GT(locked, 0);
    const int64_t refreshes = (per_frame.back()["vsync_ns"].get<int64_t>() - per_frame[0]["vsync_ns"].get<int64_t>()) / period + 1;
    EXPECT_EQ(json["refreshes"].get<int64_t>(), refreshes);
    EXPECT_EQ(json["refreshes_without_new_frame"].get<int64_t>(), without_new);
    EXPECT_NEAR(json["refreshes_without_new_frame_pct"].get<double>(), 100.0 * double(without_new) / double(refreshes), 1e-9);
    EXPECT_GT(json["refreshes_without_new_frame_pct"].get<double>(), 40.0);  // at most every 2nd refresh is new
    int64_t counted = 0;
    for (const auto& [divisor, frames] : json["frames_per_divisor"].items()) counted += frames.get<int64_t>();
    EXPECT_EQ(counted, int64_t(per_frame.size()));
    // One display error per refresh, repeats included.
    EXPECT_EQ(int64_t(r.refresh_error_deg.size()), refreshes);
}

// A replay's quality error compares real pixels: the frames a session showed, rendered again
// by the same session at its full quality, are identical (error exactly 0, even after the
// run's governor moved its scale); against a session whose full quality is twice the scale
// they differ. Offline, at a fixed scale: every frame's images are known.
class ReplayQualityTest : public testing::VulkanTest {
protected:
    std::unique_ptr<ReplaySession> session(float scale) {
        ReplaySpec spec;
        spec.offline = true;
        spec.scale = scale;
        spec.stereo = "two-pass";
        ReplayInputs in{spec, tiny_hmd(), load_scene_or_default(""), {synth("look-around", 1.0), "synth"}, 0.5, 90.0,
                        std::nullopt};
        return std::make_unique<ReplaySession>(ctx(), std::move(in));
    }
};

TEST_F(ReplayQualityTest, FramesRenderedAgainAtTheirOwnQualityMatchExactlyAndNotAtAnother) {
    const auto half = session(0.5f);
    ReplayQualityProbe probe;
    ReplaySession::Hooks hooks;
    hooks.capture = [&probe](const CapturedFrame& frame) { probe.capture(frame); };
    hooks.capture_interval_ns = 100 * kMs;
    const ReplayLoopRun run = half->run(hooks);
    ASSERT_GE(probe.captured(), 4u);
    half->renderer().set_resolution_scale(0.25f);  // as a governor would leave it
    for (const QualitySample& s : probe.measure(*half, run.result.frames)) {
        EXPECT_EQ(s.error.rmse, 0.0) << "frame " << s.frame;
        EXPECT_DOUBLE_EQ(s.resolution_scale, 0.5);
    }
    const auto full = session(1.0f);
    const std::vector<QualitySample> against_full = probe.measure(*full, run.result.frames);
    ASSERT_EQ(against_full.size(), probe.captured());
    for (const QualitySample& s : against_full) EXPECT_GT(s.error.rmse, 1e-4) << "frame " << s.frame;
    const nlohmann::json j = quality_json(against_full);
    EXPECT_EQ(j["frames"], probe.captured());
    EXPECT_GT(j["mean_rmse"].get<double>(), 1e-4);
}

// The governor's curves measured on a session's own renderer (ReplaySession::measure_curves):
// one curve per knob the governor of this session has, plus the resolution, each with the
// knob's level count; at level 0 cost 1 and error 0; at the cheapest level of every knob
// the panel has changed (the probe really set the level: with set_level skipped every error
// is 0); and the renderer is left at the session's start settings, pixel for pixel.
TEST_F(ReplayQualityTest, MeasuredCurvesCoverEveryGovernorKnobAndLeaveTheStartSettings) {
    ReplaySpec spec;
    spec.scale = 1.0f;
    spec.stereo = "two-pass";
    Effects effects = load_scene_or_default("").effects;
    effects.tonemap = TonemapEffect{};
    effects.bloom = BloomEffect{};
    effects.bloom->threshold = 0.5f;  // the embedded scene's sky passes it
    effects.bloom->sigma_deg = 12.0f;  // wide enough to need its taps on a 64-pixel eye
    effects.bloom->taps = 15;
    effects.dof = DofEffect{};
    effects.dof->aperture_m = 0.05f;
    spec.effects = effects;
    Scene scene = load_scene_or_default("");
    scene.effects = effects;
    ReplayInputs in{spec, tiny_hmd(), std::move(scene), {synth("look-around", 1.0), "synth"}, 1.0, 90.0, std::nullopt};
    ReplaySession session(ctx(), std::move(in));
    const Pose start = default_head_pose();
    session.renderer().render(start, 0);
    const StereoImages before = session.renderer().read_back();

    std::vector<std::string> lines;
    const GovernorCurves curves =
        session.measure_curves({2, 1}, [&lines](const std::string& line) { lines.push_back(line); });
    GovernorKnobs knobs(session.renderer(), supported_sample_counts(ctx()));
    std::map<std::string, int> expected{{"resolution", int(governor_config(spec).resolution_scales.size())}};
    for (QualityKnob* knob : knobs.active()) expected[knob->name()] = knob->level_count();
    ASSERT_EQ(expected.size(), 5u) << "resolution, shading_rate, ibl_level, dof_samples, bloom_taps";
    ASSERT_EQ(curves.knobs.size(), expected.size());
    EXPECT_EQ(lines.size(), expected.size());
    for (const auto& [name, levels] : expected) {
        ASSERT_TRUE(curves.knobs.count(name)) << name;
        const GovernorCurve& c = curves.knobs.at(name);
        ASSERT_EQ(c.cost.size(), size_t(levels)) << name;
        ASSERT_EQ(c.error.size(), size_t(levels)) << name;
        EXPECT_EQ(c.cost[0], 1.0) << name;
        EXPECT_EQ(c.error[0], 0.0) << name;
        EXPECT_GT(c.error.back(), 0.0) << name << ": its cheapest level changed no panel pixel";
    }
    EXPECT_EQ(curves.hmd, tiny_hmd().name);
    EXPECT_DOUBLE_EQ(curves.scale, 1.0);

    session.renderer().render(start, 0);
    const StereoImages after = session.renderer().read_back();
    EXPECT_EQ(after.panel[0], before.panel[0]);
    EXPECT_EQ(after.panel[1], before.panel[1]);
}

}  // namespace
}  // namespace parallax
