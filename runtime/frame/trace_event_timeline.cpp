#include "runtime/frame/trace_event_timeline.hpp"

#include <algorithm>
#include <string>

#include "runtime/atomic_file.hpp"

namespace parallax {
namespace {

constexpr int kPid = 1;
enum Track : int { kCpuTrack = 1, kGpuTrack = 2, kDisplayTrack = 3 };

struct TimelineBuilder {
    int64_t start_ns;
    nlohmann::json events = nlohmann::json::array();

    double us(int64_t t_ns) const { return static_cast<double>(t_ns - start_ns) * 1e-3; }

    void name_track(int tid, const char* name) {
        events.push_back({{"ph", "M"}, {"pid", kPid}, {"tid", tid}, {"name", "thread_name"},
                          {"args", {{"name", name}}}});
    }
    void slice(int tid, const std::string& name, int64_t begin_ns, int64_t end_ns,
               nlohmann::json args = nlohmann::json::object()) {
        events.push_back({{"ph", "X"}, {"pid", kPid}, {"tid", tid}, {"name", name},
                          {"ts", us(begin_ns)},
                          {"dur", std::max(0.0, us(end_ns) - us(begin_ns))},
                          {"args", std::move(args)}});
    }
    void instant(int tid, const std::string& name, int64_t t_ns) {
        events.push_back({{"ph", "i"}, {"s", "t"}, {"pid", kPid}, {"tid", tid},
                          {"name", name}, {"ts", us(t_ns)}});
    }
    void counter(const std::string& name, int64_t t_ns, nlohmann::json values) {
        events.push_back({{"ph", "C"}, {"pid", kPid}, {"name", name}, {"ts", us(t_ns)},
                          {"args", std::move(values)}});
    }
};

}  // namespace

nlohmann::json trace_timeline_json(const std::vector<FrameRecord>& frames, int64_t start_ns,
                                   int64_t refresh_period_ns) {
    TimelineBuilder timeline{start_ns};
    timeline.events.push_back({{"ph", "M"}, {"pid", kPid}, {"name", "process_name"},
                               {"args", {{"name", "parallax frame loop"}}}});
    timeline.name_track(kCpuTrack, "CPU");
    timeline.name_track(kGpuTrack, "GPU");
    timeline.name_track(kDisplayTrack, "Display");

    for (const FrameRecord& f : frames) {
        const std::string id = std::to_string(f.index);
        const nlohmann::json frame_args{{"frame", f.index}, {"missed", f.missed}};
        timeline.slice(kCpuTrack, "cpu before pose " + id, f.wake_ns, f.pose_sample_ns, frame_args);
        timeline.instant(kCpuTrack, "pose sample " + id, f.pose_sample_ns);
        timeline.slice(kCpuTrack, "predict " + id, f.pose_sample_ns, f.render_begin_ns, frame_args);
        timeline.slice(kCpuTrack, "render " + id, f.render_begin_ns, f.ready_ns, frame_args);
        const int64_t gpu_ns = static_cast<int64_t>(f.gpu_ms * 1e6);
        timeline.slice(kGpuTrack, "gpu " + id, f.ready_ns - gpu_ns, f.ready_ns, frame_args);
        timeline.slice(kDisplayTrack, (f.missed ? "missed " : "frame ") + id,
                       f.display_ns - refresh_period_ns / 2, f.display_ns + refresh_period_ns / 2,
                       frame_args);
        timeline.instant(kDisplayTrack, "predicted display " + id, f.predicted_display_ns);
        timeline.counter("frame_ms", f.ready_ns, {{"frame_ms", f.frame_ms}});
        timeline.counter("margin_ms", f.ready_ns, {{"margin_ms", f.margin_ms}});
        timeline.counter("resolution_scale", f.ready_ns, {{"scale", f.resolution_scale}});
    }
    return {{"traceEvents", std::move(timeline.events)}, {"displayTimeUnit", "ms"}};
}

void write_trace_timeline(const std::filesystem::path& path,
                          const std::vector<FrameRecord>& frames, int64_t start_ns,
                          int64_t refresh_period_ns) {
    write_file_atomic(path, trace_timeline_json(frames, start_ns, refresh_period_ns).dump() + "\n");
}

}  // namespace parallax
