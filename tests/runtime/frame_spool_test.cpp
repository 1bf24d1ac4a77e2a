#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "runtime/frame/frame_loop.hpp"
#include "runtime/frame/frame_spool.hpp"
#include "tests/runtime/scripted_work.hpp"

namespace parallax {
namespace {

using test::constant_cost;
using test::kMs;
using test::LoopRig;

FrameRecord sample_record(int64_t index) {
    FrameRecord f;
    f.index = index;
    f.wake_ns = 10 + index;
    f.pose_sample_ns = 20 + index;
    f.render_begin_ns = 30 + index;
    f.ready_ns = 40 + index;
    f.predicted_display_ns = 50 + index;
    f.display_ns = 60 + index;
    f.vsync_ns = 70 + index;
    f.cpu_ms = 1.25;
    f.gpu_ms = 2.5;
    f.frame_ms = 3.75;
    f.margin_ms = 0.5;
    f.missed = index % 2 == 1;
    f.divisor = 2;
    f.quality_level = 3;
    f.resolution_scale = 0.5946;
    f.prediction_error_deg = 0.125 * double(index);
    f.display_error_deg = std::numeric_limits<double>::quiet_NaN();  // "unknown" must survive
    f.timewarp_deg = 0.01;
    if (index % 2 == 0) f.shown_orientation = std::array<double, 4>{0.5, -0.5, 0.5, 0.5};
    if (index % 3 == 0) f.exposure = FrameExposure{0.18 * double(index + 1), 1e6};
    f.gpu_passes = {{"forward", 0, 100 + index, 200 + index}, {"lens_mesh", 1, 300, 400}};
    if (index == 2) f.gpu_passes.push_back({"bloom_blur", 0, 500, 600});  // a new name mid-run
    return f;
}

void expect_same(const FrameRecord& a, const FrameRecord& b) {
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.wake_ns, b.wake_ns);
    EXPECT_EQ(a.pose_sample_ns, b.pose_sample_ns);
    EXPECT_EQ(a.render_begin_ns, b.render_begin_ns);
    EXPECT_EQ(a.ready_ns, b.ready_ns);
    EXPECT_EQ(a.predicted_display_ns, b.predicted_display_ns);
    EXPECT_EQ(a.display_ns, b.display_ns);
    EXPECT_EQ(a.vsync_ns, b.vsync_ns);
    EXPECT_EQ(a.cpu_ms, b.cpu_ms);
    EXPECT_EQ(a.gpu_ms, b.gpu_ms);
    EXPECT_EQ(a.frame_ms, b.frame_ms);
    EXPECT_EQ(a.margin_ms, b.margin_ms);
    EXPECT_EQ(a.missed, b.missed);
    EXPECT_EQ(a.divisor, b.divisor);
    EXPECT_EQ(a.quality_level, b.quality_level);
    EXPECT_EQ(a.resolution_scale, b.resolution_scale);
    EXPECT_TRUE(a.prediction_error_deg == b.prediction_error_deg ||
                (std::isnan(a.prediction_error_deg) && std::isnan(b.prediction_error_deg)));
    EXPECT_TRUE(a.display_error_deg == b.display_error_deg ||
                (std::isnan(a.display_error_deg) && std::isnan(b.display_error_deg)));
    EXPECT_EQ(a.timewarp_deg, b.timewarp_deg);
    EXPECT_EQ(a.shown_orientation, b.shown_orientation);
    ASSERT_EQ(a.exposure.has_value(), b.exposure.has_value());
    if (a.exposure) {
        EXPECT_EQ(a.exposure->frame_luminance, b.exposure->frame_luminance);
        EXPECT_EQ(a.exposure->adapted_luminance, b.exposure->adapted_luminance);
    }
    ASSERT_EQ(a.gpu_passes.size(), b.gpu_passes.size());
    for (size_t i = 0; i < a.gpu_passes.size(); ++i) {
        EXPECT_EQ(a.gpu_passes[i].pass, b.gpu_passes[i].pass);
        EXPECT_EQ(a.gpu_passes[i].submit, b.gpu_passes[i].submit);
        EXPECT_EQ(a.gpu_passes[i].begin_ns, b.gpu_passes[i].begin_ns);
        EXPECT_EQ(a.gpu_passes[i].end_ns, b.gpu_passes[i].end_ns);
    }
}

TEST(FrameSpool, ReadsBackEveryFieldOfEveryRecordInOrder) {
    FrameSpool spool;
    std::vector<FrameRecord> written;
    for (int64_t i = 0; i < 7; ++i) {
        written.push_back(sample_record(i));
        spool.append(written.back());
    }
    EXPECT_EQ(spool.size(), 7);
    const std::vector<FrameRecord> read = spool.read_all();
    ASSERT_EQ(read.size(), written.size());
    for (size_t i = 0; i < read.size(); ++i) {
        SCOPED_TRACE(i);
        expect_same(written[i], read[i]);
    }
    // Appending after a read continues the file (the read does not truncate or rewind it).
    spool.append(sample_record(7));
    const std::vector<FrameRecord> again = spool.read_all();
    ASSERT_EQ(again.size(), 8u);
    expect_same(sample_record(7), again.back());
    expect_same(written.front(), again.front());
}

TEST(FrameSpool, AnEmptySpoolReadsNothing) {
    const FrameSpool spool;
    EXPECT_TRUE(spool.read_all().empty());
}

TEST(FrameLoop, WithoutKeepingFramesStreamsTheSameRecordsToOnFrameOnly) {
    auto run = [](bool keep, std::vector<FrameRecord>& seen) {
        LoopRig rig(90.0, constant_cost(1 * kMs, 2 * kMs));
        FrameLoopConfig config;
        config.max_frames = 20;
        config.keep_frames = keep;
        config.on_frame = [&](const FrameRecord& r) { seen.push_back(r); };
        return FrameLoop(rig.clock, rig.display, rig.work, nullptr, config).run();
    };
    std::vector<FrameRecord> kept_seen, streamed_seen;
    const FrameLoopResult kept = run(true, kept_seen);
    const FrameLoopResult streamed = run(false, streamed_seen);
    EXPECT_EQ(kept.frames.size(), 20u);
    EXPECT_EQ(kept.frame_count, 20);
    EXPECT_TRUE(streamed.frames.empty());
    EXPECT_EQ(streamed.frame_count, 20);
    ASSERT_EQ(streamed_seen.size(), kept.frames.size());
    for (size_t i = 0; i < streamed_seen.size(); ++i) {
        expect_same(kept.frames[i], streamed_seen[i]);
        // What present() said reaches the record (scripted_work.hpp: 0.04° per ms of latency).
        const FrameRecord& f = streamed_seen[i];
        EXPECT_NEAR(f.timewarp_deg, 0.04 * double(f.display_ns - f.pose_sample_ns) * 1e-6, 1e-12);
        EXPECT_TRUE(f.shown_orientation.has_value());
    }
    EXPECT_EQ(streamed.end_ns, kept.end_ns);
}

}  // namespace
}  // namespace parallax
