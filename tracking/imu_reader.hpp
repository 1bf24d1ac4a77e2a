#pragma once
// The reader thread: owns the HID device (never touched by the render thread), decodes
// tracker reports, maps device time to host time, runs the orientation fusion, and
// publishes the newest fused pose under a mutex for any thread to read.
//
// Lifecycle: Waiting (no device) -> Streaming (reports flowing) -> Stale (read error:
// unplugged) -> Streaming again once the device is back and reopened. Opening drops the
// reports queued in the device before the open (stale, from whenever it last streamed),
// sends the keep-alive, and restarts the device clock mapping.
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "tracking/device_clock.hpp"
#include "tracking/hid_transport.hpp"
#include "tracking/orientation_fusion.hpp"
#include "tracking/pose_source.hpp"
#include "tracking/rift_tracker_report.hpp"
#include "tracking/trace.hpp"

namespace parallax {

struct ImuReaderConfig {
    uint16_t vendor_id = kOculusVendorId;
    std::vector<uint16_t> product_ids{kRiftDk2ProductId, kRiftCv1ProductId};
    int read_timeout_ms = 50;         // bounded so stop() and keep-alives are never late
    int reconnect_interval_ms = 200;  // enumerate this often while the device is absent
    int max_stale_reports = 512;      // drained at open; more than the device can buffer
    FusionConfig fusion;
};

struct ImuStatus {
    PoseSourceState state = PoseSourceState::Waiting;
    std::optional<PoseSample> pose;   // last fused pose, host clock
    std::optional<ImuReading> imu;    // last raw sample (bias not removed)
    uint64_t samples = 0;             // fused samples since start
    int connections = 0;              // successful opens
};

using HostClock = std::function<int64_t()>;
int64_t steady_clock_ns();

class ImuReader {
public:
    using StateListener = std::function<void(PoseSourceState)>;

    ImuReader(HidTransport& transport, ImuReaderConfig config = {}, HostClock clock = steady_clock_ns);
    ~ImuReader();  // stops and joins the thread
    ImuReader(const ImuReader&) = delete;
    ImuReader& operator=(const ImuReader&) = delete;

    // Called on the reader thread for every state change; set before start().
    void set_state_listener(StateListener listener) { listener_ = std::move(listener); }
    void start();
    void stop();
    ImuStatus status() const;

private:
    void run();
    bool connect();
    void drain_stale_reports();
    void send_keep_alive();
    void handle_report(std::span<const uint8_t> bytes);
    void fuse(const RiftTrackerReport& report, int64_t host_now);
    void set_state(PoseSourceState s);
    bool wait_for_stop(int ms);

    HidTransport& transport_;
    const ImuReaderConfig config_;
    const HostClock clock_;
    StateListener listener_;

    // Reader-thread only.
    std::unique_ptr<HidDevice> device_;
    DeviceClock device_clock_;
    OrientationFusion fusion_;
    std::optional<int64_t> last_sample_device_ns_;
    int64_t last_keep_alive_ns_ = 0;
    uint16_t command_id_ = 0;

    // Shared with readers of status().
    mutable std::mutex mutex_;
    std::condition_variable stop_cv_;
    bool stop_requested_ = false;
    ImuStatus status_;
    std::thread thread_;
};

}  // namespace parallax
