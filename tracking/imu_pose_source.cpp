#include "tracking/imu_pose_source.hpp"

namespace parallax {

ImuPoseSource::ImuPoseSource(HidTransport& transport, ImuReaderConfig config) : reader_(transport, std::move(config)) {
    reader_.start();
}

std::optional<PoseSample> ImuPoseSource::latest(int64_t) { return reader_.status().pose; }

}  // namespace parallax
