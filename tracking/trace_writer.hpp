#pragma once
// Writes a Trace in the CSV format trace_reader reads, atomically (temp file + rename).
#include <string>

#include "tracking/trace.hpp"

namespace parallax {

std::string format_trace(const Trace& trace);
void write_trace_file(const std::string& path, const Trace& trace);

}  // namespace parallax
