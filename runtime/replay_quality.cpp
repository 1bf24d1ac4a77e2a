#include "runtime/replay_quality.hpp"

#include <algorithm>
#include <cmath>

#include "runtime/panel_error.hpp"
#include "runtime/replay_session.hpp"

namespace parallax {

void ReplayQualityProbe::capture(const CapturedFrame& frame) {
    Kept k;
    k.index = frame.index;
    k.panel = frame.images.panel;
    k.panel_width = frame.images.panel_width;
    k.panel_height = frame.images.panel_height;
    k.render_pose = frame.render_pose;
    k.display_pose = frame.display_pose;
    k.predicted_display_ns = frame.predicted_display_ns;
    kept_.push_back(std::move(k));
}

std::vector<QualitySample> ReplayQualityProbe::measure(ReplaySession& session, const std::vector<FrameRecord>& frames) {
    std::vector<QualitySample> samples;
    for (const Kept& k : kept_) {
        StereoImages shown;
        shown.panel = k.panel;
        shown.panel_width = k.panel_width;
        shown.panel_height = k.panel_height;
        const StereoImages full = session.render_full_quality(k.render_pose, k.display_pose, k.predicted_display_ns);
        QualitySample s;
        s.frame = k.index;
        const auto record = std::find_if(frames.begin(), frames.end(), [&](const FrameRecord& r) { return r.index == k.index; });
        if (record != frames.end()) {
            s.quality_level = record->quality_level;
            s.resolution_scale = record->resolution_scale;
        }
        s.error = panel_error(full, shown);
        samples.push_back(s);
    }
    return samples;
}

nlohmann::json quality_json(const std::vector<QualitySample>& samples) {
    double sum = 0.0, max = 0.0;
    nlohmann::json list = nlohmann::json::array();
    for (const QualitySample& s : samples) {
        sum += s.error.rmse;
        max = std::max(max, s.error.rmse);
        list.push_back({{"frame", s.frame}, {"quality_level", s.quality_level}, {"resolution_scale", s.resolution_scale},
                        {"rmse", s.error.rmse}, {"visible_fraction", s.error.visible_fraction}});
    }
    const double mean = samples.empty() ? 0.0 : sum / double(samples.size());
    return {{"frames", samples.size()},
            {"mean_rmse", mean},
            {"max_rmse", max},
            {"mean_psnr_db", mean > 0.0 ? nlohmann::json(20.0 * std::log10(kPsnrPeak / mean)) : nlohmann::json(nullptr)},
            {"reference", "each captured frame rendered again after the run at the start's quality (scale and every "
                          "knob at level 0) for the same render pose, display pose and display time; native panel, "
                          "both eyes, sRGB-decoded RMSE"},
            {"samples", list}};
}

}  // namespace parallax
