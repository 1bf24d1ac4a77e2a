#include "runtime/frame/trace_event_timeline.hpp"

#include <algorithm>
#include <string>

#include "base/atomic_file.hpp"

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

// One slice per submit spanning its passes, the passes nested inside it.
void gpu_slices(TimelineBuilder& timeline, const FrameRecord& f, const nlohmann::json& frame_args) {
    const std::string id = std::to_string(f.index);
    if (f.gpu_passes.empty()) {
        nlohmann::json args = frame_args;
        args["placement"] = "synthesised from the GPU time, ending at ready";
        const int64_t gpu_ns = static_cast<int64_t>(f.gpu_ms * 1e6);
        timeline.slice(kGpuTrack, "gpu " + id, f.ready_ns - gpu_ns, f.ready_ns, std::move(args));
        return;
    }
    for (size_t first = 0; first < f.gpu_passes.size();) {
        size_t last = first;
        while (last + 1 < f.gpu_passes.size() && f.gpu_passes[last + 1].submit == f.gpu_passes[first].submit) ++last;
        nlohmann::json args = frame_args;
        args["submit"] = f.gpu_passes[first].submit;
        timeline.slice(kGpuTrack, "submit " + std::to_string(f.gpu_passes[first].submit) + " frame " + id,
                       f.gpu_passes[first].begin_ns, f.gpu_passes[last].end_ns, args);
        for (size_t i = first; i <= last; ++i)
            timeline.slice(kGpuTrack, f.gpu_passes[i].pass + " " + id, f.gpu_passes[i].begin_ns,
                           f.gpu_passes[i].end_ns, args);
        first = last + 1;
    }
}

}  // namespace

nlohmann::json trace_timeline_json(const std::vector<FrameRecord>& frames, int64_t start_ns,
                                   int64_t refresh_period_ns, const nlohmann::json& run) {
    TimelineBuilder timeline{start_ns};
    timeline.events.push_back({{"ph", "M"}, {"pid", kPid}, {"name", "process_name"},
                               {"args", {{"name", "parallax frame loop"}}}});
    timeline.name_track(kCpuTrack, "CPU");
    timeline.name_track(kGpuTrack, "GPU");
    timeline.name_track(kDisplayTrack, "Display");

    for (size_t i = 0; i < frames.size(); ++i) {
        const FrameRecord& f = frames[i];
        const std::string id = std::to_string(f.index);
        const nlohmann::json frame_args{{"frame", f.index}, {"missed", f.missed}, {"divisor", f.divisor}};
        timeline.slice(kCpuTrack, "cpu before pose " + id, f.wake_ns, f.pose_sample_ns, frame_args);
        timeline.instant(kCpuTrack, "pose sample " + id, f.pose_sample_ns);
        timeline.slice(kCpuTrack, "predict " + id, f.pose_sample_ns, f.render_begin_ns, frame_args);
        timeline.slice(kCpuTrack, "render " + id, f.render_begin_ns, f.ready_ns, frame_args);
        gpu_slices(timeline, f, frame_args);
        // One slice per refresh the frame is on the panel: the first "frame" (or "missed"),
        // then each repeat until the next frame latches, "locked repeat" while within the
        // frame's divisor, "repeat" (no new frame, unplanned) beyond it.
        const int64_t vsync_to_display =
            f.display_ns - f.vsync_ns - (f.divisor * refresh_period_ns / 2 - refresh_period_ns / 2);
        const int64_t shown_until = i + 1 < frames.size() ? frames[i + 1].vsync_ns : f.vsync_ns + f.divisor * refresh_period_ns;
        for (int64_t v = f.vsync_ns, k = 0; v < shown_until && refresh_period_ns > 0; v += refresh_period_ns, ++k) {
            const std::string name = k == 0 ? (f.missed ? "missed " : "frame ") + id
                                     : k < f.divisor ? "locked repeat " + id
                                                     : "repeat " + id;
            const int64_t mid = v + vsync_to_display;
            timeline.slice(kDisplayTrack, name, mid - refresh_period_ns / 2, mid + refresh_period_ns / 2, frame_args);
        }
        timeline.instant(kDisplayTrack, "predicted display " + id, f.predicted_display_ns);
        timeline.counter("frame_ms", f.ready_ns, {{"frame_ms", f.frame_ms}});
        timeline.counter("margin_ms", f.ready_ns, {{"margin_ms", f.margin_ms}});
        timeline.counter("resolution_scale", f.ready_ns, {{"scale", f.resolution_scale}});
    }
    return {{"traceEvents", std::move(timeline.events)}, {"displayTimeUnit", "ms"}, {"otherData", run}};
}

void write_trace_timeline(const std::filesystem::path& path,
                          const std::vector<FrameRecord>& frames, int64_t start_ns,
                          int64_t refresh_period_ns, const nlohmann::json& run) {
    write_file_atomic(path, trace_timeline_json(frames, start_ns, refresh_period_ns, run).dump() + "\n");
}

}  // namespace parallax
