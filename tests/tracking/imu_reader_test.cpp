#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>

#include "imu_stream.hpp"
#include "tracking/fake_hid_transport.hpp"
#include "tracking/imu_pose_source.hpp"
#include "tracking/imu_reader.hpp"
#include "tracking/rift_keep_alive.hpp"

using namespace parallax;

namespace {

ImuReaderConfig fast_config() {
    ImuReaderConfig c;
    c.reconnect_interval_ms = 2;
    c.read_timeout_ms = 5;
    return c;
}

bool wait_until_drained(const FakeHidTransport& fake) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!fake.drained()) {
        if (std::chrono::steady_clock::now() > deadline) return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return true;
}

void push_all(FakeHidTransport& fake, const std::vector<std::vector<uint8_t>>& reports) {
    for (const auto& r : reports) fake.push(r);
}

double angle_deg(const glm::dquat& a, const glm::dquat& b) { return glm::degrees(rotation_angle_between(a, b)); }

}  // namespace

TEST(ImuReader, StillHeadsetConvergesToGravityAligned) {
    FakeHidTransport fake(kOculusVendorId, kRiftDk2ProductId);
    test::ImuStreamBuilder s;
    s.truth = glm::angleAxis(glm::radians(25.0), glm::normalize(glm::dvec3(1, 0, 1)));  // tilted headset
    s.still(2.0);
    push_all(fake, s.reports);
    ImuReader reader(fake, fast_config());
    reader.start();
    ASSERT_TRUE(wait_until_drained(fake));
    const ImuStatus st = reader.status();
    ASSERT_TRUE(st.pose);
    EXPECT_EQ(st.state, PoseSourceState::Streaming);
    // Gravity measured in the head frame, mapped to world, must point straight up.
    const glm::dvec3 accel_world = st.pose->pose.orientation * st.imu->accel;
    EXPECT_LT(glm::degrees(std::acos(glm::normalize(accel_world).y)), 0.2);
    EXPECT_EQ(st.samples, 2000u);
    // The keep-alive went out at open.
    ASSERT_FALSE(fake.feature_reports_sent().empty());
    EXPECT_EQ(fake.feature_reports_sent().front()[0], kRiftKeepAliveReportId);
}

TEST(ImuReader, NinetyDegreeTurnAboutEachAxisIntegratesWithinOneDegree) {
    const glm::dvec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    for (const auto& axis : axes) {
        FakeHidTransport fake(kOculusVendorId, kRiftCv1ProductId);
        test::ImuStreamBuilder s;
        s.still(0.5);
        const glm::dquat start = s.truth;
        s.rotate(axis * glm::radians(90.0), 1.0);  // 90 deg/s for 1 s
        s.still(0.5);
        push_all(fake, s.reports);
        ImuReader reader(fake, fast_config());
        reader.start();
        ASSERT_TRUE(wait_until_drained(fake));
        const glm::dquat fused = reader.status().pose->pose.orientation;
        EXPECT_NEAR(angle_deg(start, fused), 90.0, 1.0) << "axis " << axis.x << axis.y << axis.z;
        EXPECT_LT(angle_deg(s.truth, fused), 1.0);
    }
}

TEST(ImuReader, UnplugAndReplugReportsStatesKeepsPoseAndResumes) {
    FakeHidTransport fake(kOculusVendorId, kRiftDk2ProductId);
    // Stale reports queued at open claim a violent spin; fusing them would wreck the pose.
    test::ImuStreamBuilder junk;
    junk.rotate(glm::dvec3(0, 20.0, 0), 0.05);
    fake.queue_stale_reports(junk.reports);

    test::ImuStreamBuilder s;
    s.still(0.3);
    s.rotate(glm::dvec3(0, glm::radians(90.0), 0), 0.5);  // 45 deg yaw
    push_all(fake, s.reports);
    fake.push(FakeHidTransport::Unplug{4});
    test::ImuStreamBuilder after;  // after replug the device clock restarted
    after.timestamp_us = 0;
    after.truth = s.truth;
    after.rotate(glm::dvec3(0, glm::radians(90.0), 0), 0.5);  // another 45 deg
    push_all(fake, after.reports);

    std::mutex m;
    std::vector<PoseSourceState> states;
    ImuReader reader(fake, fast_config());
    reader.set_state_listener([&](PoseSourceState st) {
        std::lock_guard lock(m);
        states.push_back(st);
    });
    reader.start();
    ASSERT_TRUE(wait_until_drained(fake));
    reader.stop();
    const std::vector<PoseSourceState> expected = {PoseSourceState::Streaming, PoseSourceState::Stale,
                                                   PoseSourceState::Streaming};
    EXPECT_EQ(states, expected);
    EXPECT_EQ(fake.opens(), 2);
    EXPECT_EQ(reader.status().connections, 2);
    // Resumed from the kept pose: 90 deg total, the stale spin never fused.
    EXPECT_LT(angle_deg(after.truth, reader.status().pose->pose.orientation), 1.0);
}

TEST(ImuReader, NoDeviceStaysWaitingAndStopsPromptly) {
    FakeHidTransport fake(kOculusVendorId, kRiftDk2ProductId);
    fake.push(FakeHidTransport::Unplug{1'000'000});
    ImuReaderConfig c = fast_config();
    c.product_ids = {0x9999};  // never enumerates
    ImuPoseSource source(fake, c);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    EXPECT_EQ(source.state(), PoseSourceState::Waiting);
    EXPECT_FALSE(source.latest(0));
}
