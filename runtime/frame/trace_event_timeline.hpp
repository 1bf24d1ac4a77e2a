#pragma once
// The frame loop as a Chrome trace-event timeline (JSON object format), loadable in
// Perfetto and chrome://tracing: CPU, GPU and display tracks with one slice per phase and
// frame, plus counters for frame time, margin and resolution scale.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/frame/frame_record.hpp"

namespace parallax {

// Timestamps are microseconds since `start_ns` (the loop's start on its clock).
nlohmann::json trace_timeline_json(const std::vector<FrameRecord>& frames, int64_t start_ns,
                                   int64_t refresh_period_ns);
void write_trace_timeline(const std::filesystem::path& path,
                          const std::vector<FrameRecord>& frames, int64_t start_ns,
                          int64_t refresh_period_ns);

}  // namespace parallax
