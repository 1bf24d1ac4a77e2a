#pragma once
// The DK2/CV1 stop streaming tracker reports unless the host keeps them alive: feature
// report 0x11, re-sent well within the interval it announces (docs/tracking.md).
#include <array>
#include <cstdint>

namespace parallax {

inline constexpr uint8_t kRiftKeepAliveReportId = 0x11;
inline constexpr uint16_t kRiftKeepAliveIntervalMs = 10'000;  // the device streams this long per keep-alive
inline constexpr int kRiftKeepAliveResendMs = 3'000;          // resend well before it lapses

// [0] 0x11, [1..2] command id (u16 LE), [3] 0x0B (keep the tracker report 0x0B
// streaming), [4..5] interval in ms (u16 LE).
std::array<uint8_t, 6> encode_rift_keep_alive(uint16_t command_id, uint16_t interval_ms = kRiftKeepAliveIntervalMs);

}  // namespace parallax
