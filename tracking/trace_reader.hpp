#pragma once
// Reads the project's CSV trace format (docs/tracking.md, "Trace format"):
//   # comment lines
//   t_ns,px,py,pz,qx,qy,qz,qw[,gx,gy,gz,ax,ay,az]
//   one sample per line, t_ns strictly increasing
// Bad input throws InputError "file.csv:LINE: problem". The only silent repairs are
// normalising a quaternion within 1e-3 of unit length and flipping q -> -q so consecutive
// samples stay on the shorter arc.
#include <string>

#include "tracking/trace.hpp"

namespace parallax {

// How far from unit length a quaternion may be and still be normalised silently.
inline constexpr double kQuaternionNormTolerance = 1e-3;

Trace read_trace_file(const std::string& path);

// Parses trace text; `name` is used in error messages in place of the file name.
Trace parse_trace(const std::string& text, const std::string& name);

}  // namespace parallax
