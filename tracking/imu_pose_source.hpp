#pragma once
// A live headset IMU as a pose source: the reader thread fuses, latest() only copies the
// newest fused pose out (never blocks on the device). Orientation only; position stays 0.
#include "tracking/imu_reader.hpp"
#include "tracking/pose_source.hpp"

namespace parallax {

class ImuPoseSource final : public PoseSource {
public:
    explicit ImuPoseSource(HidTransport& transport, ImuReaderConfig config = {});

    std::optional<PoseSample> latest(int64_t now_ns) override;
    PoseSourceState state() const override { return reader_.status().state; }
    std::string describe() const override { return "hid imu"; }
    ImuStatus status() const { return reader_.status(); }

private:
    ImuReader reader_;
};

}  // namespace parallax
