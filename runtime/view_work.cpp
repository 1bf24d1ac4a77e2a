#include "runtime/view_work.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/quaternion.hpp>

#include "tracking/quaternion_math.hpp"

namespace parallax {

PresentingWork::PresentingWork(FrameWork& inner, StereoRenderer& renderer, Swapchain& swapchain, ViewWindow& window)
    : inner_(inner), renderer_(renderer), swapchain_(swapchain), window_(window) {}

void PresentingWork::cpu_work_before_pose(const FrameContext& frame) {
    window_.poll_events();  // input needs no pose, and the mouse pose is read right after
    inner_.cpu_work_before_pose(frame);
}

double PresentingWork::render(double resolution_scale) {
    const double gpu_ms = inner_.render(resolution_scale);
    swapchain_.blit_panels(renderer_.panel_image(), renderer_.panel_extent());
    return gpu_ms;
}

std::optional<PoseSample> MousePoseSource::latest(int64_t now_ns) {
    const MouseLook& look = window_.mouse_look();
    PoseSample sample;
    sample.t_ns = now_ns;
    sample.pose.orientation = glm::angleAxis(look.yaw_rad, glm::dvec3(0.0, 1.0, 0.0)) *
                              glm::angleAxis(look.pitch_rad, glm::dvec3(1.0, 0.0, 0.0));
    return sample;
}

LivePoseWork::LivePoseWork(Clock& clock, StereoRenderer& renderer, PoseSource& source, const Pose& scene_start,
                           std::unique_ptr<PosePredictor> predictor, bool timewarp)
    : clock_(clock),
      renderer_(renderer),
      source_(source),
      scene_start_(scene_start),
      predictor_(std::move(predictor)),
      timewarp_(timewarp),
      predicted_(scene_start),
      warp_target_(scene_start) {}

void LivePoseWork::sample_pose(int64_t now_ns) {
    const std::optional<PoseSample> sample = source_.latest(now_ns);
    // Only strictly newer samples: a source polled faster than it streams repeats itself.
    if (!sample || (anchor_ && sample->t_ns <= newest_ns_)) return;
    // A NaN or non-unit pose is refused by the predictor, which keeps predicting from its
    // last good state and counts it (the view report's predictor_rejected_samples); it
    // must not become the anchor either.
    if (!predictor_->observe(*sample)) return;
    if (!anchor_) anchor_ = anchor_trace(sample->pose, scene_start_);
    newest_ns_ = sample->t_ns;
}

Pose LivePoseWork::predicted_at(int64_t display_ns) const {
    if (!anchor_) return scene_start_;
    // A late frame may hold samples newer than its display time: show the newest pose.
    return to_scene(*anchor_, predictor_->predict(std::max(display_ns, newest_ns_)));
}

void LivePoseWork::predict(int64_t display_ns) {
    display_ns_ = display_ns;
    predicted_ = predicted_at(display_ns);
    warp_target_ = predicted_;
}

double LivePoseWork::render(double resolution_scale) {
    if (resolution_scale != scale_) {
        renderer_.set_resolution_scale(static_cast<float>(resolution_scale));
        scale_ = resolution_scale;
    }
    const FrameStats scene = renderer_.render_scene(predicted_, display_ns_);  // Δt from display times
    if (timewarp_) {
        sample_pose(clock_.now_ns());  // late latch, as ReplayWork does
        warp_target_ = predicted_at(display_ns_);
    }
    const FrameStats panel = renderer_.composite(warp_target_);
    timewarp_deg_ = rotation_angle_between(predicted_.orientation, warp_target_.orientation) * 180.0 / M_PI;
    return scene.gpu_ms + panel.gpu_ms;
}

}  // namespace parallax
