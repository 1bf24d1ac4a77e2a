#pragma once
// The frame loop as a Chrome trace-event timeline (JSON object format), loadable in
// Perfetto and chrome://tracing: CPU, GPU and display tracks with one slice per phase and
// frame, plus counters for frame time, margin and resolution scale. GPU slices are the
// device's timestamps on the loop's clock, one per submit with its passes nested inside;
// a record without them (a work that cannot place them) gets one slice ending at `ready`
// whose length is the measured GPU time, marked as synthesised.
#include <cstdint>
#include <filesystem>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/frame/frame_record.hpp"

namespace parallax {

// Timestamps are microseconds since `start_ns` (the loop's start on its clock). `run`
// (e.g. panel mode, cadence figures) is written as the trace's "otherData", which Perfetto
// shows as the trace's metadata.
nlohmann::json trace_timeline_json(const std::vector<FrameRecord>& frames, int64_t start_ns,
                                   int64_t refresh_period_ns,
                                   const nlohmann::json& run = nlohmann::json::object());
void write_trace_timeline(const std::filesystem::path& path,
                          const std::vector<FrameRecord>& frames, int64_t start_ns,
                          int64_t refresh_period_ns,
                          const nlohmann::json& run = nlohmann::json::object());

}  // namespace parallax
