#pragma once
// Keeps the frame inside its budget by trading quality. Levels run from 0 (full quality)
// downwards along a ladder of joint settings (a resolution scale and a level per knob).
// Without measured errors the ladder is the fixed order: first the render-resolution scale
// (1.0 to 0.25, each step about 0.71x the pixels), then the registered knobs, one step at a
// time, in registration order. With the resolution's and every knob's measured error per
// level, each step is the change with the least error per cost saved
// (runtime/frame/pareto_ladder.hpp). It lowers
// when the smoothed frame time approaches the budget and raises only when the level above
// is predicted to fit with room to spare, for a sustained time; see docs/frame-loop.md.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/frame/exp_smoothing.hpp"
#include "runtime/frame/pareto_ladder.hpp"
#include "runtime/frame/quality_knob.hpp"

namespace parallax {

// 2^(-k/4) for k = 0..8: 1.0, 0.84, 0.71, 0.59, 0.5, 0.42, 0.35, 0.30, 0.25. Geometric, so
// every step changes the pixel count by the same factor (~0.71) and two steps halve it.
std::vector<double> default_resolution_scales();

struct BudgetGovernorConfig {
    std::vector<double> resolution_scales = default_resolution_scales();
    // The measured error of each resolution scale against full resolution (one value per
    // scale); empty: not measured, and the ladder keeps the fixed order.
    std::vector<double> resolution_error;
    // The measured frame-cost factor of each resolution scale relative to the first (one
    // value per scale, [0] = 1); empty: the model, scale² (the pixel count).
    std::vector<double> resolution_cost;
    // With every error measured, plan the ladder by the measured trade; false keeps the
    // fixed order anyway (`parallax replay --ladder fixed`: the comparison the trade is
    // measured against).
    bool plan_by_trade = true;
    // Lower when the smoothed frame time exceeds this share of the budget for lower_hold:
    // long enough that a one-off spike (the pacer's business) does not cost quality, short
    // against the seconds a user would watch a stuttering image.
    double lower_above = 0.92;
    int64_t lower_hold_ns = 100'000'000;
    // When lowering, go to the best level predicted to land under this share.
    double lower_target = 0.80;
    // Raise only when the level above is predicted under this share; the gap to
    // lower_above plus the step size is the hysteresis band.
    double raise_below = 0.78;
    // ... and only after the headroom has lasted this long.
    int64_t raise_hold_ns = 1'000'000'000;
    // After a change: frames the renderer needs to settle (reallocated targets) are
    // ignored, then at least min_samples frames and settle_ns are measured before judging.
    int ignore_frames_after_change = 1;
    int min_samples = 3;
    int64_t settle_ns = 100'000'000;
    double cost_tau_ns = 100e6;
    // A level measured over budget is predicted by that measurement, not by the model,
    // for this long: the level that just failed is not retried while it still would fail.
    int64_t memory_ns = 10'000'000'000;
    int initial_level = 0;
};

struct QualitySetting {
    int level = 0;
    double resolution_scale = 1.0;
};

struct GovernorChange {
    int64_t frame = 0;
    int level = 0;
    double resolution_scale = 1.0;
    std::string reason;
    std::vector<std::pair<std::string, int>> knobs;  // each registered knob's level, in order
};

class BudgetGovernor {
public:
    // Throws std::invalid_argument on an empty or non-decreasing scale list.
    explicit BudgetGovernor(const BudgetGovernorConfig& config = {});

    // Non-owning: the knob must outlive the governor. Added knobs start at full quality.
    void add_knob(QualityKnob& knob);

    int level_count() const;
    int level() const { return level_; }
    double resolution_scale() const;
    QualitySetting setting() const { return {level_, resolution_scale()}; }

    // One finished frame that ran at the current level: its measured start-to-complete
    // time and the budget it had. Returns true when the level changed (for the next frame).
    bool observe(int64_t frame_index, int64_t now_ns, int64_t frame_ns, int64_t budget_ns);

    // Before the loop: one frame of the current level, measured outside the clock with its
    // first-use costs already paid (a calibration frame). Its time becomes the level's
    // cost; over the lowering line, the governor moves at once to the level predicted under
    // the target, as observe() does after its samples and hold. A start at native
    // resolution at 13 fps would otherwise show half a second of slow, irregular frames
    // before the first change. Logged at frame 0. Returns true when the level changed.
    bool observe_calibration(int64_t now_ns, int64_t frame_ns, int64_t budget_ns);

    // Forces a level (fixed-quality runs). Logged like any change.
    void set_level(int64_t frame_index, int level, const std::string& reason);

    // Every change, starting with the initial level at frame 0.
    const std::vector<GovernorChange>& changes() const { return changes_; }
    double smoothed_frame_ns() const { return cost_.value; }
    // The ladder: per level, the resolution scale's index and each knob's level, in order.
    const std::vector<JointLevels>& ladder() const { return ladder_; }
    // True when the ladder follows the measured trade, false for the fixed order.
    bool ordered_by_measured_trade() const { return by_trade_; }
    // The cost ratio of ladder step `step` (level step+1 over level step) as measured while
    // running, once both levels have been measured within memory_ns of each other; nullopt
    // until then (the model's ratio is used).
    std::optional<double> measured_step_ratio(int step) const;

private:
    struct LevelMemory {
        double cost_ns = 0.0;
        int64_t at_ns = 0;
        bool valid = false;
    };

    // Relative frame cost of a level under the model (pixels x knob factors); 1 at level 0.
    double model_cost_factor(int level) const;
    // Rebuilds the ladder from the resolution scales and the knobs (on every add_knob).
    void plan();
    double predicted_cost_ns(int level, int64_t now_ns) const;
    int level_to_lower_to(double budget_ns, int64_t now_ns) const;
    void apply(int64_t frame_index, int level, std::string reason, int64_t now_ns);

    BudgetGovernorConfig config_;
    std::vector<QualityKnob*> knobs_;
    std::vector<KnobCurve> curves_;  // [0] the resolution, then one per knob
    std::vector<JointLevels> ladder_;
    bool by_trade_ = false;
    int level_ = 0;
    std::vector<GovernorChange> changes_;
    std::vector<LevelMemory> memory_;
    // Per ladder step, its measured cost ratio (see measured_step_ratio): an absolute cost
    // goes stale when the load changes, a ratio between neighbours much less so, and the
    // model's ratio (scale² × knob factors) overstates what a step saves whenever part of
    // the frame does not scale — after a long stay low it would never raise again.
    std::vector<std::optional<double>> step_ratio_;
    void measure_step_ratios();
    std::optional<int> came_from_;  // the level before the last change
    bool step_measured_ = true;
    double step_ratio(int step) const;

    SmoothedValue cost_;  // at the current level, restarted on every change
    int frames_since_change_ = 0;
    int samples_ = 0;
    bool has_changed_ = false;
    int64_t changed_at_ns_ = 0;
    bool has_sample_time_ = false;
    int64_t last_sample_ns_ = 0;
    bool headroom_ = false;
    int64_t headroom_since_ns_ = 0;
    bool over_ = false;
    int64_t over_since_ns_ = 0;
};

}  // namespace parallax
