#pragma once
// The governor's measured curves for one scene on one headset at one full-quality scale:
// per knob (the resolution and each governor knob), the frame-cost factor and the error of
// every level against full quality, both measured by `parallax tradeoff --curve FILE` on
// the native panel (sRGB-decoded RMSE, so every knob's error is in one space and they can
// be added). `parallax replay --curves FILE` plans the governor's ladder from them
// (docs/frame-loop.md, "The ladder by the measured trade"). The project ships such files
// for its scenes in replays/curves/.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runtime/frame/pareto_ladder.hpp"

namespace parallax {

struct GovernorCurve {
    std::vector<std::string> levels;  // what each level is, dearest first (level 0 = full quality)
    std::vector<double> cost;         // frame GPU time relative to level 0; cost[0] = 1
    std::vector<double> error;        // panel RMSE against level 0; error[0] = 0
    std::string measured;             // how: device, frames, date (free text, for the reader)
};

struct GovernorCurves {
    std::string scene;  // the scene file's name ("sun_shadows.json"), or "embedded:<name>"
    std::string hmd;    // the headset profile's name
    double scale = 1.0;  // the full-quality render scale the resolution levels go down from
    std::map<std::string, GovernorCurve> knobs;  // "resolution", "shading_rate", ...
};

// How a scene is named in a curves file: its file name, so a file measured from the
// repository root matches a replay started from anywhere; the embedded scene by its name.
std::string curves_scene_name(const std::string& scene_path, const std::string& embedded_name);

// Strict: unknown fields, missing ones, curves of unequal lengths, a first level not
// (1, 0), costs not positive and finite or errors negative all throw InputError naming
// the file and the field.
GovernorCurves load_governor_curves(const std::filesystem::path& file);
// Whole or not at all (base/atomic_file.hpp).
void save_governor_curves(const std::filesystem::path& file, const GovernorCurves& curves);

// `file`'s curves with `knob`'s replaced (the file is created when missing). Throws
// InputError when the file exists but was measured for another scene, headset or scale.
GovernorCurves merge_governor_curve(const std::filesystem::path& file, const GovernorCurves& identity,
                                    const std::string& knob, const GovernorCurve& curve);

// Throws InputError (naming `source`) unless the curves were measured for this scene,
// headset and scale.
void require_curves_match(const GovernorCurves& curves, const std::string& source, const std::string& scene,
                          const std::string& hmd, double scale);

KnobCurve to_knob_curve(const std::string& name, const GovernorCurve& curve);

}  // namespace parallax
