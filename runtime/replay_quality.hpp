#pragma once
// A replay's image error against full quality, measured offline: the frames a governed
// replay showed (captured every --frames-every seconds while it ran: the panel images and
// the poses and display time they were rendered for) are rendered again after the run at
// the session's full quality — its start scale and every knob at level 0 — for the same
// poses, and the two panels compared (runtime/panel_error.hpp). What a governor's ladder
// costs in accuracy for the frame time it bought: `parallax replay --quality-error`, and
// the comparison of the measured-trade ladder against the fixed order (docs/frame-loop.md).
#include <cstdint>
#include <vector>

#include <nlohmann/json.hpp>

#include "runtime/frame/frame_record.hpp"
#include "runtime/image_error.hpp"
#include "runtime/replay_work.hpp"

namespace parallax {

class ReplaySession;

struct QualitySample {
    int64_t frame = 0;
    int quality_level = 0;
    double resolution_scale = 1.0;
    ImageError error;  // native panel, both eyes, against the full-quality frame
};

class ReplayQualityProbe {
public:
    // While the replay runs (a ReplaySession::Hooks capture): keeps the panels and poses.
    void capture(const CapturedFrame& frame);
    size_t captured() const { return kept_.size(); }
    // After the run: renders every kept frame at full quality with the session's renderer
    // (which it leaves at full quality) and compares. `frames`: the run's records, for
    // each frame's level.
    std::vector<QualitySample> measure(ReplaySession& session, const std::vector<FrameRecord>& frames);

private:
    struct Kept {
        int64_t index = 0;
        std::array<std::vector<uint8_t>, 2> panel;
        uint32_t panel_width = 0, panel_height = 0;
        Pose render_pose, display_pose;
        int64_t predicted_display_ns = 0;
    };
    std::vector<Kept> kept_;
};

// {"frames": N, "mean_rmse", "max_rmse", "mean_psnr_db" (of the mean RMSE), "samples": [...]}.
nlohmann::json quality_json(const std::vector<QualitySample>& samples);

}  // namespace parallax
