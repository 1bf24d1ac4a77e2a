#include "tracking/trace_writer.hpp"

#include <cstdio>

#include "base/atomic_file.hpp"

namespace parallax {
namespace {

// 9 significant digits: quaternions stay unit to ~1e-9 and positions to < 1 um, which
// the reader's 1e-3 normalisation tolerance and any metric here never notice.
void append_number(std::string& out, double v) {
    char buf[32];
    const int n = std::snprintf(buf, sizeof buf, ",%.9g", v);
    out.append(buf, static_cast<size_t>(n));
}

void append_sample(std::string& out, const PoseSample& s, const ImuReading* imu) {
    out += std::to_string(s.t_ns);
    const auto& p = s.pose.position;
    const auto& q = s.pose.orientation;
    for (double v : {p.x, p.y, p.z, q.x, q.y, q.z, q.w}) append_number(out, v);
    if (imu)
        for (double v : {imu->gyro.x, imu->gyro.y, imu->gyro.z, imu->accel.x, imu->accel.y, imu->accel.z})
            append_number(out, v);
    out += '\n';
}

}  // namespace

std::string format_trace(const Trace& trace) {
    std::string out;
    out.reserve(trace.samples.size() * 96 + 256);
    for (const auto& c : trace.comments) out += "# " + c + "\n";
    out += trace.has_imu() ? "t_ns,px,py,pz,qx,qy,qz,qw,gx,gy,gz,ax,ay,az\n" : "t_ns,px,py,pz,qx,qy,qz,qw\n";
    for (size_t i = 0; i < trace.samples.size(); ++i)
        append_sample(out, trace.samples[i], trace.has_imu() ? &trace.imu[i] : nullptr);
    return out;
}

void write_trace_file(const std::string& path, const Trace& trace) {
    write_file_atomic(path, format_trace(trace));
}

}  // namespace parallax
