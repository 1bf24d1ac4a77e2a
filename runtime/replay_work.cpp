#include "runtime/replay_work.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tracking/predictor_registry.hpp"
#include "tracking/quaternion_math.hpp"

namespace parallax {
namespace {

double degrees(double radians) { return radians * 180.0 / M_PI; }

}  // namespace

TraceAnchor anchor_trace(const Pose& trace_first, const Pose& scene_start) {
    TraceAnchor anchor;
    anchor.rotation = renormalized(scene_start.orientation * glm::inverse(trace_first.orientation));
    anchor.translation = scene_start.position - anchor.rotation * trace_first.position;
    return anchor;
}

Pose to_scene(const TraceAnchor& anchor, const Pose& trace_pose) {
    Pose pose;
    pose.position = anchor.rotation * trace_pose.position + anchor.translation;
    pose.orientation = renormalized(anchor.rotation * trace_pose.orientation);
    return pose;
}

ReplayWork::ReplayWork(Clock& clock, StereoRenderer& renderer, Trace trace, const TraceAnchor& anchor,
                       const ReplayWorkConfig& config, FrameCapture capture)
    : clock_(clock),
      renderer_(renderer),
      trace_(std::move(trace)),
      anchor_(anchor),
      config_(config),
      capture_(std::move(capture)),
      predictor_(make_predictor(config.predictor.empty() ? default_predictor_model() : config.predictor)),
      predictor_name_(predictor_->name()) {
    if (trace_.samples.empty()) throw std::invalid_argument("ReplayWork: empty trace");
}

int64_t ReplayWork::host_time(size_t sample) const {
    return frame_.run_start_ns + (trace_.samples[sample].t_ns - trace_.samples.front().t_ns);
}

Pose ReplayWork::truth_at(int64_t host_ns) {
    const int64_t t = trace_.samples.front().t_ns + (host_ns - frame_.run_start_ns);
    return pose_at(trace_, t, &truth_hint_);
}

void ReplayWork::feed_until(int64_t now_ns) {
    while (next_sample_ < trace_.samples.size() && host_time(next_sample_) <= now_ns) {
        newest_sample_ns_ = host_time(next_sample_);
        predictor_->observe({newest_sample_ns_, trace_.samples[next_sample_].pose});
        ++next_sample_;
    }
}

void ReplayWork::cpu_work_before_pose(const FrameContext& frame) {
    frame_ = frame;
    // Nothing here needs the pose; the renderer culls and records after predict(), since
    // its culling frustum is the predicted one.
}

void ReplayWork::sample_pose(int64_t now_ns) {
    // The loop never samples before its start, and the trace's first sample plays at the
    // start, so there is always at least one sample.
    feed_until(now_ns);
}

int64_t ReplayWork::prediction_target(int64_t display_ns) const {
    return std::max(display_ns, newest_sample_ns_);
}

void ReplayWork::predict(int64_t display_ns) {
    predicted_ = predictor_->predict(prediction_target(display_ns));
    warp_target_ = predicted_;
}

double ReplayWork::render(double resolution_scale) {
    if (resolution_scale != scale_) {
        renderer_.set_resolution_scale(static_cast<float>(resolution_scale));
        scale_ = resolution_scale;
    }
    // Δt of adaptation and blur: the difference of predicted display times (what the eye sees).
    const FrameStats scene = renderer_.render_scene(to_scene(anchor_, predicted_), frame_.predicted_display_ns);
    if (scene.exposure) exposure_ = FrameExposure{scene.exposure->frame_luminance, scene.exposure->adapted_luminance};
    if (config_.timewarp) {
        // Late latch: the newest samples, predicted to the same display time over the
        // (shorter) remaining horizon.
        const int64_t warp_ns = config_.offline ? frame_.predicted_display_ns - config_.offline_warp_lead_ns
                                                : clock_.now_ns();
        feed_until(warp_ns);
        warp_target_ = predictor_->predict(prediction_target(frame_.predicted_display_ns));
    }
    const FrameStats panel = renderer_.composite(to_scene(anchor_, warp_target_));
    timewarp_deg_ = degrees(rotation_angle_between(predicted_.orientation, warp_target_.orientation));
    gpu_passes_.clear();
    int submit = 0;
    for (const FrameStats* stats : {&scene, &panel}) {
        for (const PassTime& p : stats->passes) {
            auto& [sum, count] = pass_ms_[p.pass];
            sum += p.gpu_ms;
            ++count;
            gpu_passes_.push_back({p.pass, submit, p.begin_host_ns, p.end_host_ns});
        }
        ++submit;
    }
    if (renderer_.options().work_counters) {
        FrameWorkCounters counters{scene.pass_counters, scene.draw_calls, scene.descriptor_binds,
                                   scene.pipeline_binds, scene.uploaded_bytes + panel.uploaded_bytes};
        counters.passes.insert(counters.passes.end(), panel.pass_counters.begin(), panel.pass_counters.end());
        counters_.push_back(std::move(counters));
    }
    return scene.gpu_ms + panel.gpu_ms;
}

FrameErrors ReplayWork::present(const DisplayedFrame& frame) {
    // Against the time the photons were actually shown: a missed frame is shown late and
    // its error grows with the delay, as a user would see it.
    const Pose truth = truth_at(frame.display_ns);
    FrameErrors errors;
    errors.prediction_error_deg = degrees(rotation_angle_between(predicted_.orientation, truth.orientation));
    errors.display_error_deg = degrees(rotation_angle_between(warp_target_.orientation, truth.orientation));
    errors.timewarp_deg = timewarp_deg_;
    const glm::dquat& q = warp_target_.orientation;
    errors.shown_orientation = std::array<double, 4>{q.w, q.x, q.y, q.z};
    errors.exposure = exposure_;
    if (capture_ && config_.capture_interval_ns > 0 &&
        frame.display_ns - frame_.run_start_ns >= next_capture_ns_) {
        const StereoImages images = renderer_.read_back();
        capture_({frame.index, images, to_scene(anchor_, predicted_), to_scene(anchor_, warp_target_),
                  frame_.predicted_display_ns});
        const int64_t since_start = frame.display_ns - frame_.run_start_ns;
        next_capture_ns_ = (since_start / config_.capture_interval_ns + 1) * config_.capture_interval_ns;
    }
    return errors;
}

std::vector<double> ReplayWork::refresh_display_error_deg(const std::vector<FrameRecord>& frames, int64_t period_ns,
                                                          int64_t vsync_to_display_ns) {
    std::vector<double> errors;
    if (frames.empty() || period_ns <= 0) return errors;
    size_t shown = 0;
    for (int64_t vsync = frames.front().vsync_ns; vsync <= frames.back().vsync_ns; vsync += period_ns) {
        while (shown + 1 < frames.size() && frames[shown + 1].vsync_ns <= vsync) ++shown;
        if (!frames[shown].shown_orientation) continue;
        const auto& [w, x, y, z] = *frames[shown].shown_orientation;
        const Pose truth = truth_at(vsync + vsync_to_display_ns);
        errors.push_back(degrees(rotation_angle_between(glm::dquat(w, x, y, z), truth.orientation)));
    }
    return errors;
}

std::map<std::string, double> ReplayWork::mean_pass_gpu_ms() const {
    std::map<std::string, double> mean;
    for (const auto& [name, sum_count] : pass_ms_)
        mean[name] = sum_count.second > 0 ? sum_count.first / double(sum_count.second) : 0.0;
    return mean;
}

}  // namespace parallax
