// parallax trace synth | record: produce trace files (docs/tracking.md, "Traces").
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>
#include <thread>

#include "runtime/commands/command.hpp"
#include "base/input_error.hpp"
#include "tracking/hidapi_transport.hpp"
#include "tracking/imu_pose_source.hpp"
#include "tracking/trace_pose_source.hpp"
#include "tracking/trace_reader.hpp"
#include "tracking/trace_synth.hpp"
#include "tracking/trace_writer.hpp"

namespace parallax {
namespace {

struct RecordOptions {
    std::string source = "trace";
    std::string trace;
    double seconds = 10.0;
    double rate_hz = 120.0;
    std::string out;
};

int run_synth(const SynthOptions& o, const std::string& out) {
    const Trace trace = synthesize_trace(o);
    write_trace_file(out, trace);
    std::printf("%s: %zu samples of %s\n", out.c_str(), trace.samples.size(), o.kind.c_str());
    return 0;
}

// Replays a trace file through TracePoseSource in simulated time (no waiting): the
// recording is the source resampled at --rate.
Trace record_trace_source(const RecordOptions& o) {
    if (o.trace.empty()) throw InputError("trace record: --source trace needs --trace FILE");
    TracePoseSource source(read_trace_file(o.trace), 0, o.trace);
    Trace out;
    const auto n = static_cast<int64_t>(o.seconds * o.rate_hz);
    for (int64_t i = 0; i <= n; ++i) {
        const auto t = static_cast<int64_t>(static_cast<double>(i) * 1e9 / o.rate_hz);
        if (auto s = source.latest(t)) out.samples.push_back(*s);
        if (source.state() == PoseSourceState::Ended) break;
    }
    return out;
}

// Polls the live headset IMU at --rate for --seconds of wall time.
Trace record_hid_source(const RecordOptions& o) {
    HidapiTransport transport;
    ImuPoseSource source(transport);
    Trace out;
    const auto period = std::chrono::nanoseconds(static_cast<int64_t>(1e9 / o.rate_hz));
    const auto start = std::chrono::steady_clock::now();
    auto next = start;
    while (std::chrono::steady_clock::now() - start < std::chrono::duration<double>(o.seconds)) {
        next += period;
        std::this_thread::sleep_until(next);
        const auto s = source.latest(steady_clock_ns());
        if (s && (out.samples.empty() || s->t_ns > out.samples.back().t_ns)) {
            out.samples.push_back(*s);
            if (auto imu = source.status().imu) out.imu.push_back(*imu);
        }
    }
    if (out.imu.size() != out.samples.size()) out.imu.clear();
    return out;
}

int run_record(const RecordOptions& o) {
    if (!(o.seconds > 0) || !(o.rate_hz > 0)) throw InputError("trace record: --seconds and --rate must be > 0");
    Trace t;
    if (o.source == "trace") t = record_trace_source(o);
    else if (o.source == "hid") t = record_hid_source(o);
    else throw InputError("--source: unknown source '" + o.source + "' (known: hid, trace)");
    if (t.samples.empty()) {
        std::fprintf(stderr, "parallax: trace record: no pose received from %s\n", o.source.c_str());
        return 1;
    }
    t.comments = {"Recorded by parallax trace record --source " + o.source};
    write_trace_file(o.out, t);
    std::printf("%s: %zu samples from %s\n", o.out.c_str(), t.samples.size(), o.source.c_str());
    return 0;
}

void add_synth(CLI::App& trace, CommandResult& result) {
    auto o = std::make_shared<SynthOptions>();
    auto out = std::make_shared<std::string>();
    CLI::App* cmd = trace.add_subcommand("synth", "Generate a synthetic head-motion trace");
    cmd->add_option("--kind", o->kind, "look-around | fast-turns | walking | sitting")->required();
    cmd->add_option("--seconds", o->seconds, "duration")->required();
    cmd->add_option("--rate", o->rate_hz, "sample rate, Hz")->required();
    cmd->add_option("--seed", o->seed, "random seed")->required();
    cmd->add_option("--out", *out, "output CSV")->required();
    cmd->add_option("--noise-deg", o->noise_deg, "orientation noise sigma per axis (default: per kind)");
    cmd->add_option("--noise-mm", o->noise_mm, "position noise sigma per axis (default: per kind)");
    cmd->add_option("--jitter-ms", o->jitter_ms, "host-clock stamp delay, uniform in [0, J]");
    cmd->add_flag("--imu", o->with_imu, "add ideal gyro/accel columns");
    cmd->callback([o, out, &result] { result.exit_code = run_synth(*o, *out); });
}

void add_record(CLI::App& trace, CommandResult& result) {
    auto o = std::make_shared<RecordOptions>();
    CLI::App* cmd = trace.add_subcommand("record", "Record a pose source to a trace");
    cmd->add_option("--source", o->source, "hid (live headset IMU) | trace (replay --trace)");
    cmd->add_option("--trace", o->trace, "input trace for --source trace");
    cmd->add_option("--seconds", o->seconds, "how long to record");
    cmd->add_option("--rate", o->rate_hz, "sampling rate, Hz");
    cmd->add_option("--out", o->out, "output CSV")->required();
    cmd->callback([o, &result] { result.exit_code = run_record(*o); });
}

}  // namespace

void register_trace_command(CLI::App& app, CommandResult& result) {
    CLI::App* trace = app.add_subcommand("trace", "Synthesise or record head-motion traces");
    trace->require_subcommand(1);
    add_synth(*trace, result);
    add_record(*trace, result);
}

}  // namespace parallax
