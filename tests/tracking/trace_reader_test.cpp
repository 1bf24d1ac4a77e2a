#include <gtest/gtest.h>

#include <fstream>

#include "base/input_error.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_writer.hpp"

using namespace parallax;

namespace {

const std::string kHeader = "# comment\nt_ns,px,py,pz,qx,qy,qz,qw\n";
const std::string kRow0 = "0,0,1.6,0,0,0,0,1\n";

std::string error_of(const std::string& text) {
    try {
        parse_trace(text, "bad.csv");
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST(TraceReader, ReadsValidTraceAndRepairs) {
    // Row 2: norm 1.0005 (normalised); row 3: q -> -q flip (moved to the shorter arc).
    const Trace t = parse_trace(kHeader + kRow0 + "1000,0,1.6,0,0,0,0,1.0005\n2000,0,1.6,0,0,0,0,-1\n", "ok.csv");
    ASSERT_EQ(t.samples.size(), 3u);
    EXPECT_DOUBLE_EQ(t.samples[1].pose.orientation.w, 1.0);
    EXPECT_DOUBLE_EQ(t.samples[2].pose.orientation.w, 1.0);
    EXPECT_EQ(t.comments.front(), "comment");
    EXPECT_FALSE(t.has_imu());
}

TEST(TraceReader, ReadsImuColumnsAndRoundTrips) {
    const std::string text =
        "t_ns,px,py,pz,qx,qy,qz,qw,gx,gy,gz,ax,ay,az\n0,0,0,0,0,0,0,1,0.1,0.2,0.3,0,9.8,0\n";
    const Trace t = parse_trace(text, "imu.csv");
    ASSERT_TRUE(t.has_imu());
    EXPECT_DOUBLE_EQ(t.imu[0].gyro.z, 0.3);
    const Trace back = parse_trace(format_trace(t), "again.csv");
    EXPECT_DOUBLE_EQ(back.imu[0].accel.y, 9.8);
}

TEST(TraceReader, BadInputsNameFileAndLine) {
    EXPECT_EQ(error_of(""), "bad.csv:1: empty file");
    EXPECT_EQ(error_of("# only a comment\n"), "bad.csv:1: no header line t_ns,px,py,pz,qx,qy,qz,qw");
    EXPECT_EQ(error_of(kHeader), "bad.csv:2: no samples after the header");
    EXPECT_EQ(error_of(kHeader + kRow0 + "1000,0,1.6,0,nan,0,0,1\n"), "bad.csv:4: column 'qx': not finite: 'nan'");
    EXPECT_EQ(error_of(kHeader + kRow0 + "1000,0,abc,0,0,0,0,1\n"), "bad.csv:4: column 'py': not a number: 'abc'");
    EXPECT_EQ(error_of(kHeader + kRow0 + "1000,0,1.6,0,0,0,1\n"), "bad.csv:4: expected 8 fields, got 7");
    EXPECT_EQ(error_of(kHeader + kRow0 + "1000,0,1.6,0,0,0,0,0.5\n"),
              "bad.csv:4: quaternion norm 0.5 is not unit length (tolerance 0.001)");
    EXPECT_EQ(error_of(kHeader + kRow0 + "0,0,1.6,0,0,0,0,1\n"),
              "bad.csv:4: t_ns 0 is not after the previous sample's 0 (timestamps must strictly increase)");
    EXPECT_EQ(error_of(kHeader + kRow0 + "1000,0,1.6,0,0,0"), "bad.csv:4: truncated last line (file does not end with a newline)");
    EXPECT_EQ(error_of("t_ns,px,py,pz,qw,qx,qy,qz\n"), "bad.csv:1: header column 5 is 'qw', expected 'qx'");
    EXPECT_EQ(error_of(kHeader + "1.5,0,1.6,0,0,0,0,1\n"), "bad.csv:3: column 't_ns': not an integer nanosecond time: '1.5'");
}

TEST(TraceReader, ReadsSharedTracesAsTheyAre) {
    const std::string dir = std::string(PARALLAX_SHARED_DATA) + "/traces/";
    if (!std::ifstream(dir + "optitrack_gameplay_120hz.csv")) GTEST_SKIP() << "skipped: ../shared/data not found";
    for (const char* f : {"optitrack_gameplay_120hz.csv", "optitrack_gameplay_hostclock.csv"}) {
        const Trace t = read_trace_file(dir + f);
        EXPECT_EQ(t.samples.size(), 13479u) << f;
    }
}

TEST(TraceReader, MissingFileIsInputError) {
    EXPECT_THROW(read_trace_file("/nonexistent/x.csv"), InputError);
}
