// decode_rift_tracker_report on arbitrary bytes (any length, any report id). A decoded
// report must encode back to bytes that decode to the same values.
#include <cstdlib>
#include <span>

#include "tracking/rift_tracker_report.hpp"

namespace {

bool same(const parallax::RiftTrackerReport& a, const parallax::RiftTrackerReport& b) {
    if (a.last_command_id != b.last_command_id || a.sample_count != b.sample_count ||
        a.running_sample_count != b.running_sample_count || a.temperature_centi_c != b.temperature_centi_c ||
        a.timestamp_us != b.timestamp_us || a.valid_samples != b.valid_samples || a.magnetometer != b.magnetometer) {
        return false;
    }
    for (size_t i = 0; i < a.valid_samples; ++i) {
        if (a.samples[i].accel != b.samples[i].accel || a.samples[i].gyro != b.samples[i].gyro) return false;
    }
    return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const auto report = parallax::decode_rift_tracker_report(std::span<const uint8_t>(data, size));
    if (!report) return 0;
    if (report->valid_samples > parallax::kRiftSamplesPerReport) std::abort();
    const auto bytes = parallax::encode_rift_tracker_report(*report);
    const auto again = parallax::decode_rift_tracker_report(bytes);
    if (!again || !same(*report, *again)) std::abort();
    return 0;
}
