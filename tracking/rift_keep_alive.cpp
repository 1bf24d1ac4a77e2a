#include "tracking/rift_keep_alive.hpp"

#include "tracking/rift_tracker_report.hpp"

namespace parallax {

std::array<uint8_t, 6> encode_rift_keep_alive(uint16_t command_id, uint16_t interval_ms) {
    return {kRiftKeepAliveReportId,
            static_cast<uint8_t>(command_id),
            static_cast<uint8_t>(command_id >> 8),
            kRiftTrackerReportId,
            static_cast<uint8_t>(interval_ms),
            static_cast<uint8_t>(interval_ms >> 8)};
}

}  // namespace parallax
