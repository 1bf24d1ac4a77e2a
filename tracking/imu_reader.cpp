#include "tracking/imu_reader.hpp"

#include <array>
#include <chrono>

#include "tracking/rift_keep_alive.hpp"

namespace parallax {
namespace {

constexpr int64_t kSamplePeriodNs = 1'000'000;  // DK2/CV1 IMU samples at 1 kHz

}  // namespace

int64_t steady_clock_ns() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

ImuReader::ImuReader(HidTransport& transport, ImuReaderConfig config, HostClock clock)
    : transport_(transport), config_(std::move(config)), clock_(std::move(clock)), fusion_(config_.fusion) {}

ImuReader::~ImuReader() { stop(); }

void ImuReader::start() {
    if (thread_.joinable()) return;
    {
        std::lock_guard lock(mutex_);
        stop_requested_ = false;
    }
    thread_ = std::thread([this] { run(); });
}

void ImuReader::stop() {
    {
        std::lock_guard lock(mutex_);
        stop_requested_ = true;
    }
    stop_cv_.notify_all();
    if (thread_.joinable()) thread_.join();
    device_.reset();
}

ImuStatus ImuReader::status() const {
    std::lock_guard lock(mutex_);
    return status_;
}

bool ImuReader::wait_for_stop(int ms) {
    std::unique_lock lock(mutex_);
    return stop_cv_.wait_for(lock, std::chrono::milliseconds(ms), [&] { return stop_requested_; });
}

void ImuReader::set_state(PoseSourceState s) {
    {
        std::lock_guard lock(mutex_);
        if (status_.state == s) return;
        status_.state = s;
    }
    if (listener_) listener_(s);  // outside the lock: the listener may call status()
}

void ImuReader::run() {
    std::array<uint8_t, 256> buf{};
    while (!wait_for_stop(0)) {
        if (!device_ && !connect()) {
            wait_for_stop(config_.reconnect_interval_ms);
            continue;
        }
        const int n = device_->read_timeout(buf, config_.read_timeout_ms);
        if (n < 0) {  // unplugged or broken: keep the last pose, flagged stale
            device_.reset();
            std::optional<PoseSample> last;
            {
                std::lock_guard lock(mutex_);
                last = status_.pose;
            }
            set_state(last ? PoseSourceState::Stale : PoseSourceState::Waiting);
            continue;
        }
        if (n > 0) handle_report(std::span<const uint8_t>(buf.data(), static_cast<size_t>(n)));
        if (clock_() - last_keep_alive_ns_ > int64_t{kRiftKeepAliveResendMs} * 1'000'000) send_keep_alive();
    }
}

bool ImuReader::connect() {
    for (uint16_t pid : config_.product_ids) {
        for (const HidDeviceInfo& info : transport_.enumerate(config_.vendor_id, pid)) {
            device_ = transport_.open(info.path);
            if (!device_) continue;
            drain_stale_reports();
            device_clock_.reset();  // the counter may have restarted while away
            last_sample_device_ns_.reset();
            send_keep_alive();
            std::lock_guard lock(mutex_);
            ++status_.connections;
            return true;
        }
    }
    return false;
}

void ImuReader::drain_stale_reports() {
    // Reports buffered before the open describe motion from whenever the device last
    // streamed; fusing them would replay the past. Non-blocking reads until empty.
    std::array<uint8_t, 256> buf{};
    for (int i = 0; i < config_.max_stale_reports; ++i)
        if (device_->read_timeout(buf, 0) <= 0) return;
}

void ImuReader::send_keep_alive() {
    last_keep_alive_ns_ = clock_();
    if (!device_) return;
    const auto report = encode_rift_keep_alive(command_id_++);
    device_->send_feature(report);  // a failure shows up as a read error next
}

void ImuReader::handle_report(std::span<const uint8_t> bytes) {
    const auto report = decode_rift_tracker_report(bytes);
    if (!report || report->valid_samples == 0) return;  // other report ids: not ours
    fuse(*report, clock_());
    set_state(PoseSourceState::Streaming);
}

void ImuReader::fuse(const RiftTrackerReport& report, int64_t host_now) {
    const int64_t first_ns = device_clock_.unwrap_us(report.timestamp_us);
    const int64_t newest_ns = first_ns + static_cast<int64_t>(report.valid_samples - 1) * kSamplePeriodNs;
    device_clock_.observe(newest_ns, host_now);
    for (size_t i = 0; i < report.valid_samples; ++i) {
        const int64_t t = first_ns + static_cast<int64_t>(i) * kSamplePeriodNs;
        // The step since the previous sample covers samples the report had no room for.
        const int64_t dt_ns = last_sample_device_ns_ ? t - *last_sample_device_ns_ : kSamplePeriodNs;
        last_sample_device_ns_ = t;
        const RiftImuSample& s = report.samples[i];
        fusion_.update(s.gyro, s.accel, static_cast<double>(dt_ns) * 1e-9);
    }
    const RiftImuSample& newest = report.samples[report.valid_samples - 1];
    std::lock_guard lock(mutex_);
    status_.pose = PoseSample{device_clock_.to_host(newest_ns), Pose{glm::dvec3(0.0), fusion_.orientation()}};
    status_.imu = ImuReading{newest.gyro, newest.accel};
    status_.samples += report.valid_samples;
}

}  // namespace parallax
